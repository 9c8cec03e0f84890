// The Seeds panel: the experiment the page holds over N seeds in Web
// Workers. Its rows are the CLI's: each checksum is `nestedq run --link
// <link> --seed <seed> --json`'s, the JSON-lines download is what `nestedq
// sweep --first-seed s --seeds N` writes and `nestedq merge` reads it; Cancel
// stops the workers; an edit marks the results stale; a row opens its seed
// in the main view (whose run then ends on the row's checksum); a failing
// worker shows its message while the others finish; `&seeds=N` in a link
// offers the run and never enters the experiment; bad N is refused.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { start, open, runSteps, about, shot, text, linkFor, presetConfig, cliCommand, closePage } from './helpers.mjs';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const STEPS = 20_000;

let env;
let link; // eq16, STEPS steps, seed 11
before(async () => {
  env = await start();
  const { page, close } = await open(env.browser, env.base);
  const c = await presetConfig(page, 'eq16');
  c.seed = 11;
  c.phases[0].steps = STEPS;
  link = (await linkFor(page, c)).slice(1);
  await close();
});
after(async () => { await env.close(); });

function nestedq(...args) {
  return execFileSync(...cliCommand(...args), { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
}

/** Runs N seeds from the panel and waits for `finished` rows (finished or failed). */
async function runSeeds(page, n, { finished = n, workers = 2 } = {}) {
  await page.fill('#seeds-n', String(n));
  await page.fill('#seeds-workers', String(workers));
  await page.click('#seeds-run');
  await page.waitForFunction((k) => document.querySelectorAll('#seeds-table [data-checksum], #seeds-table [data-failed-seed]').length === k
    && !document.querySelector('#seeds-run').disabled, finished, { timeout: 120_000 });
}

/** The finished rows: [{ seed, checksum }] by seed. */
function rows(page) {
  return page.$$eval('#seeds-table [data-checksum]', (trs) => trs.map((tr) => ({ seed: Number(tr.dataset.seed), checksum: tr.dataset.checksum })));
}

/** Clicks `button` and saves the file it downloads; returns its path. */
async function downloaded(page, button, dir) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(button)]);
  const path = join(dir, d.suggestedFilename());
  await d.saveAs(path);
  return path;
}

test('N seeds from the experiment\'s seed: every checksum is the CLI\'s, the JSON lines are the sweep\'s and merge reads them', async () => {
  const { page, errors } = await open(env.browser, `${env.base}#${link}`);
  assert.equal(await page.inputValue('#seeds-n'), '8', 'N is 8 by default');
  assert.match(await text(page, '#seeds-range'), /Seeds 11–18/);
  await runSeeds(page, 4);
  const got = await rows(page);
  assert.deepEqual(got.map((r) => r.seed), [11, 12, 13, 14]);
  assert.match(await text(page, '#seeds-status'), /^4 of 4 seeds finished/);
  for (const { seed, checksum } of got) {
    const cli = JSON.parse(nestedq('run', '--link', link, '--seed', String(seed), '--json'));
    assert.equal(checksum, cli.checksum, `seed ${seed}: page = nestedq run --link … --seed ${seed}`);
  }
  // The views drew: bands with an optimum line, the near-optimum share, the shape table.
  assert.match(await text(page, '#seeds-reward-note'), /over 4 seeds.*Dashed: the optimum/);
  assert.ok(await page.locator('#seeds-reward-plot canvas').count() > 0);
  assert.match(await text(page, '#seeds-near-note'), /of 4 greedy policies/);
  assert.match(await text(page, '#seeds-skill-note'), /^Q9 Find blue panel/);
  assert.equal(await page.locator('#seeds-shapes tr[data-trace="Q9 World1"]').count() > 0, true);
  await shot(page, 'seeds-run');

  const dir = mkdtempSync(join(tmpdir(), 'nestedq-seeds-'));
  try {
    const jsonl = await downloaded(page, '#seeds-jsonl', dir);
    const csvPath = await downloaded(page, '#seeds-csv', dir);
    const lines = readFileSync(jsonl, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const sweep = nestedq('sweep', '--link', link, '--first-seed', '11', '--seeds', '4').trim().split('\n').map((l) => JSON.parse(l));
    assert.deepEqual(lines, sweep, 'the page writes the lines `nestedq sweep --first-seed 11 --seeds 4` writes');
    const merged = nestedq('merge', jsonl);
    assert.match(merged, /\| \(defaults\) \| 4 \|/, merged);
    assert.doesNotMatch(merged, /missing/);
    const csv = readFileSync(csvPath, 'utf8').trim().split('\n');
    assert.match(csv[0], /^seed,reward_per_step,greedy_reward_per_step,optimum_reward_per_step,Q9 World1,Q9 World2,Q10 World1,Q10 World2,checksum$/);
    assert.deepEqual(csv.slice(1).map((l) => [Number(l.split(',')[0]), l.split(',').at(-1)]), got.map((r) => [r.seed, r.checksum]));
    // The page's file and the CLI's merge together: the same runs, not a clash.
    const both = nestedq('merge', jsonl, jsonl);
    assert.match(both, /\| \(defaults\) \| 4 \|/);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a row opens its seed in the main view, whose run ends on the row\'s checksum; an edit marks the results stale', async () => {
  const { page, errors } = await open(env.browser, `${env.base}#${link}`);
  await runSeeds(page, 3);
  const row = (await rows(page))[2];
  await page.click(`#seeds-table [data-seed="${row.seed}"]`);
  await page.waitForFunction((s) => document.querySelector('#about-what').textContent.includes(`seed ${s}`), row.seed);
  assert.ok(await page.locator('#seeds-stale').isHidden(), 'another seed of the same experiment is not an edit');
  assert.equal(await page.locator(`#seeds-table tr.current[data-seed="${row.seed}"]`).count(), 1);
  await runSteps(page, STEPS);
  assert.equal((await about(page)).checksum, row.checksum, 'the main view, run to the end, gives the row\'s checksum');

  // An edit: another experiment in the main view.
  await page.selectOption('#preset', 'eq17');
  await page.click('#load-preset');
  await page.waitForFunction(() => document.querySelector('#about-what').textContent.startsWith('eq17'));
  assert.ok(await page.locator('#seeds-stale').isVisible(), 'the results are marked stale');
  assert.match(await page.locator('.seeds-card').getAttribute('class'), /\bstale\b/);
  assert.equal((await rows(page)).length, 3, 'the old rows stay, marked, never mixed with the new experiment');
  await shot(page, 'seeds-stale');
  // Re-run on request: the new experiment's seeds (cancelled at once: eq17 is 1 M steps a seed).
  await page.fill('#seeds-n', '2');
  await page.click('#seeds-rerun');
  assert.ok(await page.locator('#seeds-stale').isHidden());
  assert.doesNotMatch(await page.locator('.seeds-card').getAttribute('class'), /\bstale\b/);
  assert.equal((await rows(page)).length, 0, 'the new run starts from no rows');
  await page.click('#seeds-cancel');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('Cancel terminates the workers: the finished rows stay, nothing more arrives', async () => {
  const { page, errors, close } = await open(env.browser, env.base); // eq16, 1 M steps a seed
  await page.fill('#seeds-n', '4');
  await page.fill('#seeds-workers', '2');
  await page.click('#seeds-run');
  await page.waitForFunction(() => window.playground.seeds.pool.states.some((s) => s.steps > 0));
  // The display follows the workers within a quarter of a second (PROGRESS_MS).
  await page.waitForFunction(() => /steps;/.test(document.querySelector('#seeds-status').textContent));
  assert.match(await text(page, '#seeds-status'), /of 4 seeds, .* steps; about .* left/);
  assert.equal(await page.evaluate(() => window.playground.seeds.pool.running.size), 2, 'two workers run at once');
  await page.click('#seeds-cancel');
  // On a loaded machine a seed may finish before the click lands: it stays.
  const cancelled = (await text(page, '#seeds-status')).match(/^Cancelled: (\d) of 4 seeds had finished/);
  assert.ok(cancelled, await text(page, '#seeds-status'));
  const finished = Number(cancelled[1]);
  assert.ok(finished < 4, 'Cancel came before the last seed finished');
  assert.equal(await page.evaluate(() => window.playground.seeds.pool.running.size), 0, 'every worker terminated');
  const before = await page.evaluate(() => window.playground.seeds.pool.states.map((s) => s.steps));
  await page.waitForTimeout(1500);
  assert.deepEqual(await page.evaluate(() => window.playground.seeds.pool.states.map((s) => s.steps)), before, 'no progress after Cancel');
  assert.equal(await page.locator('#seeds-table [data-checksum]').count(), finished, 'the finished rows stay, no other');
  assert.ok(await page.isEnabled('#seeds-run'));
  const statuses = await page.$$eval('#seeds-list li', (lis) => lis.map((li) => li.dataset.status));
  assert.deepEqual([...statuses].sort(), [...Array(finished).fill('done'), ...Array(4 - finished).fill('cancelled')].sort());
  assert.deepEqual(errors, []);
  await close();
});

test('a failing worker shows its message in its row and the other seeds finish', async () => {
  const { page, errors } = await open(env.browser, `${env.base}?fail-seed=12#${link}`);
  await runSeeds(page, 3);
  assert.deepEqual((await rows(page)).map((r) => r.seed), [11, 13]);
  const failed = page.locator('#seeds-table [data-failed-seed="12"]');
  assert.match(await failed.textContent(), /failed: panicked at [\s\S]*test hook: seed 12 was made to fail/);
  assert.match(await text(page, '#seeds-status'), /2 of 3 seeds finished .*1 failed/);
  // The worker's panic is its own: the main view's engine runs on.
  await runSteps(page, 1000);
  assert.equal(await page.locator('#panic').isHidden(), true);
  await shot(page, 'seeds-failed');
  // The worker's panic hook reports it on the console; nothing else does.
  assert.ok(errors.length > 0 && errors.every((e) => /^console: nestedq engine panicked at [\s\S]*test hook: seed 12/.test(e)), errors.join('\n'));
  await closePage(page);
});

test('a link with &seeds=N offers to run N seeds; N stays out of the experiment and its checksum', async () => {
  const plain = await open(env.browser, `${env.base}#${link}`);
  await runSteps(plain.page, 2000);
  const want = await about(plain.page);
  await plain.close();

  const { page, errors } = await open(env.browser, `${env.base}#${link}&seeds=3`);
  assert.equal(await page.inputValue('#seeds-n'), '3');
  assert.match(await text(page, '#seeds-offer'), /over 3 seeds/);
  assert.ok(page.url().endsWith('&seeds=3'), 'the address keeps N');
  assert.equal(await page.evaluate(() => window.playground.experiment.link()), link, 'the experiment\'s link has no N');
  assert.ok((await page.inputValue('#share-link')).endsWith('&seeds=3'), 'the share link carries N');
  await runSteps(page, 2000);
  assert.deepEqual(await about(page), want, 'the same run as the link without &seeds');
  await page.click('#seeds-offer-run');
  await page.waitForFunction(() => document.querySelectorAll('#seeds-table [data-checksum]').length === 3, null, { timeout: 120_000 });
  assert.ok(await page.locator('#seeds-offer').isHidden());
  assert.deepEqual(errors, []);
  await closePage(page);

  const bad = await open(env.browser, `${env.base}#${link}&seeds=99`);
  assert.match(await text(bad.page, '#seeds-error'), /seeds: must be an integer in \[1, 64\], got "99"/);
  assert.match(await text(bad.page, '#about-what'), /^eq16 · nested · seed 11/, 'the experiment opened');
  assert.ok(!bad.page.url().includes('&seeds='), 'a bad N is dropped from the address');
  assert.deepEqual(bad.errors, []);
  await bad.close();
});

test('bad input is refused naming the range: N outside 1–64, a last seed past 2^53 − 1, too many steps', async () => {
  const { page, errors } = await open(env.browser, `${env.base}#${link}`);
  for (const n of ['0', '65', '2.5']) {
    await page.fill('#seeds-n', n);
    await page.click('#seeds-run');
    assert.match(await text(page, '#seeds-error'), new RegExp(`^seeds: must be an integer in \\[1, 64\\], got ${n.replace('.', '\\.')}$`), n);
  }
  assert.equal(await page.evaluate(() => window.playground.seeds.pool), null, 'nothing ran');
  await page.fill('#seed', String(2 ** 53 - 3));
  await page.locator('#seed').dispatchEvent('change');
  await page.waitForFunction(() => document.querySelector('#about-what').textContent.includes('seed 9007199254740989'));
  await page.fill('#seeds-n', '4');
  await page.click('#seeds-run');
  assert.match(await text(page, '#seeds-error'), /^seed: must be at most 9007199254740988 for 4 seeds .*2\^53 − 1/);
  await page.fill('#seeds-n', '3');
  await page.click('#seeds-run');
  assert.ok(await page.locator('#seeds-error').isHidden(), 'the last seed may be 2^53 − 1');
  await page.waitForFunction(() => document.querySelectorAll('#seeds-table [data-checksum]').length === 3, null, { timeout: 120_000 });
  assert.deepEqual((await rows(page)).map((r) => r.seed), [2 ** 53 - 3, 2 ** 53 - 2, 2 ** 53 - 1]);

  const c = await presetConfig(page, 'eq16');
  c.phases[0].steps = 1e12;
  const long = await open(env.browser, `${env.base}${await linkFor(page, c)}`);
  await long.page.fill('#seeds-n', '2');
  await long.page.click('#seeds-run');
  assert.match(await text(long.page, '#seeds-error'), /^phases: 2 seeds × 1000000000000 steps .* more than the page runs \(2000000000 in all\).*nestedq sweep --link … --first-seed 1 --seeds 2/);
  assert.deepEqual(errors, []);
  assert.deepEqual(long.errors, []);
  await closePage(page);
  await long.close();
});

test('a flat learner\'s seeds: rows and reward bands, and the skill views say there is no skill', async () => {
  const { page, errors, close } = await open(env.browser, env.base);
  const c = await presetConfig(page, 'eq16');
  c.learner.kind = 'flat';
  c.phases[0].steps = 5_000;
  await page.goto(`${env.base}${await linkFor(page, c)}`);
  await page.waitForSelector('body[data-ready="1"]');
  await runSeeds(page, 2);
  assert.equal((await rows(page)).length, 2);
  assert.match(await text(page, '#seeds-skill-note'), /only primitives/);
  assert.match(await text(page, '#seeds-shapes-view'), /no skills to trace/);
  assert.match(await text(page, '#seeds-reward-note'), /over 2 seeds/);
  assert.deepEqual(errors, []);
  await close();
});

test('only the worker imports the engine under seeds/, and nothing there touches the page\'s handle', () => {
  const dir = fileURLToPath(new URL('../../www/js/seeds/', import.meta.url));
  const files = readdirSync(dir).filter((n) => n.endsWith('.js')).sort();
  assert.ok(files.includes('worker.js') && files.includes('pool.js') && files.includes('panel.js'));
  for (const f of files) {
    const src = readFileSync(dir + f, 'utf8');
    assert.equal(/['"`](?:\.{1,2}\/)+pkg\//.test(src), f === 'worker.js', `${f}: imports pkg/ only in the worker`);
    assert.ok(!/\.handle\b/.test(src), `${f} does not touch the experiment's handle`);
  }
});
