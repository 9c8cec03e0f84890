// The Seeds panel in site/ (what `make site` publishes) under a sub-path on
// a plain static server: the worker modules ship and load there, with the
// optimised engine built without test hooks, so `?fail-seed=` does nothing
// and every seed finishes with the native checksum.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readdirSync, statSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { startSite, open, text, cliCommand, closePage } from './helpers.mjs';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const SITE = fileURLToPath(new URL('../../site/', import.meta.url));

let env;
before(async () => { env = await startSite(); });
after(async () => { await env.close(); });

test('site/ ships the Seeds panel\'s modules', () => {
  const files = readdirSync(SITE, { recursive: true }).filter((f) => statSync(SITE + f).isFile());
  for (const f of ['worker.js', 'pool.js', 'panel.js', 'bands.js', 'results.js', 'exportRows.js', 'linkParam.js']) assert.ok(files.includes(`js/seeds/${f}`), `site/js/seeds/${f}`);
  for (const f of ['seedReward.js', 'seedSkill.js', 'seedNear.js', 'seedShapes.js', 'seedTable.js', 'seedBandPlot.js']) assert.ok(files.includes(`js/views/${f}`), `site/js/views/${f}`);
});

test('under a sub-path, the workers run the seeds with the native checksums and the test hook is absent', async () => {
  const link = execFileSync(...cliCommand('link', '--preset', 'eq16', '--steps', '10000', '--seed', '21'),
    { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
  const { page, errors } = await open(env.browser, `${env.base}?fail-seed=22#${link}&seeds=2`);
  await page.click('#seeds-offer-run');
  await page.waitForFunction(() => document.querySelectorAll('#seeds-table [data-checksum], #seeds-table [data-failed-seed]').length === 2, null, { timeout: 120_000 });
  assert.match(await text(page, '#seeds-status'), /^2 of 2 seeds finished/);
  const rows = await page.$$eval('#seeds-table [data-checksum]', (trs) => trs.map((tr) => [Number(tr.dataset.seed), tr.dataset.checksum]));
  assert.deepEqual(rows.map(([s]) => s), [21, 22], 'the fail-seed parameter does nothing without the test hooks');
  for (const [seed, checksum] of rows) {
    const cli = JSON.parse(execFileSync(...cliCommand('run', '--link', link, '--seed', String(seed), '--json'),
      { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }));
    assert.equal(checksum, cli.checksum, `seed ${seed}`);
  }
  assert.deepEqual(errors, []);
  await closePage(page);
});
