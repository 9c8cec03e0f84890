// site/ (what `make site` publishes, built by `make test-e2e` first) as a
// static host serves it: a plain static server (python3 -m http.server, none
// of the dev server's headers) under a sub-path, as GitHub Pages serves
// https://<user>.github.io/<repo>/. The page loads and plays, its share link
// is its own sub-path address and replays the same run, the hostile-link
// cases hold, and its meta CSP refuses inline script on its own.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { startSite, open, runSteps, about, shot, text, value, closePage } from './helpers.mjs';
import { namesAreText, badHashesAreText, metaPolicyHolds } from './hostileCases.mjs';

const SITE = fileURLToPath(new URL('../../site/', import.meta.url));
/** The native checksum of eq16, seed 7, after 20,000 steps (tests/common/checksums.rs). */
const EQ16_SEED7_20K = readFileSync(fileURLToPath(new URL('../common/checksums.rs', import.meta.url)), 'utf8')
  .match(/EQ16_SEED7_20K: u64 = 0x([0-9a-f_]+);/)[1].replaceAll('_', '');
// The eq16 seed-7 link written by the engine before configuration version 2,
// whose run EQ16_SEED7_20K is the checksum of.
const V1_LINK = readFileSync(fileURLToPath(new URL('../fixtures/v1/eq16-seed7.link', import.meta.url)), 'utf8').trim();

let env;
before(async () => { env = await startSite(); });
after(async () => { await env.close(); });

test('site/ holds what the page needs and nothing the tests need', () => {
  const files = readdirSync(SITE, { recursive: true }).filter((f) => statSync(SITE + f).isFile()).sort();
  assert.deepEqual(files.filter((f) => /\.(d\.ts|md|map)$|test/.test(f)), [], 'no .d.ts, docs, maps or tests');
  for (const f of ['index.html', 'style.css', 'favicon.svg', 'js/main.js', 'pkg/nestedq.js', 'pkg/nestedq_bg.wasm', 'vendor/uPlot.esm.js', 'vendor/uPlot.min.css', 'vendor/LICENSE']) {
    assert.ok(files.includes(f), `site/${f}`);
  }
  const glue = readFileSync(SITE + 'pkg/nestedq.js', 'utf8');
  assert.ok(glue.includes('lastPanic'), 'the panic hook ships');
  assert.ok(!glue.includes('forcePanic'), 'the test hooks do not');
});

test('under a sub-path on a plain static server, the page loads and plays without console errors', async () => {
  const { page, errors } = await open(env.browser, env.base);
  const headers = (await page.request.get(env.base)).headers();
  assert.equal(headers['content-security-policy'], undefined, 'the server sends no policy: the meta alone applies');
  assert.match(page.url(), new RegExp(`^${env.base}#v1\\.`));
  assert.match(await text(page, '#about-what'), /^eq16 · nested · seed 1/);
  await page.click('#play');
  await page.waitForFunction(() => window.playground.experiment.handle.steps() > 500);
  await page.click('#play');
  assert.equal(await text(page, '#play'), 'Play');
  assert.equal(await page.evaluate(() => typeof window.playground.experiment.handle.forcePanic), 'undefined', 'no test hooks in the engine');
  await shot(page, 'site-load');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('the share link is the sub-path page address and replays the same run, with the native checksum', async () => {
  // A version-1 link from before version 2 opens in the shipped page too.
  const { page, errors } = await open(env.browser, `${env.base}#${V1_LINK}`);
  await page.waitForFunction(() => document.querySelector('#about-what').textContent.includes('seed 7'));
  const link = await value(page, '#share-link');
  assert.ok(link.startsWith(`${env.base}#v1.`), `${link} starts with the page's own address`);
  assert.equal(link, page.url());
  await runSteps(page, 20_000);
  const here = await about(page);
  assert.equal(here.checksum, EQ16_SEED7_20K, 'the optimised engine runs exactly as the native one');

  const fresh = await open(env.browser, link);
  await runSteps(fresh.page, 20_000);
  assert.deepEqual(await about(fresh.page), here, 'same steps, reward sum and checksum in a fresh page');
  assert.deepEqual(errors, []);
  assert.deepEqual(fresh.errors, []);
  await closePage(page);
  await fresh.close();
});

test('hostile links: HTML and script in names are shown as text and never run', () => namesAreText(env, 'site-'));

test('hostile links: echoed text, garbage and a 1 MB hash give a message, nothing runs, the page plays', () => badHashesAreText(env, 'site-'));

test('with no header, the meta CSP refuses an inline script', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await metaPolicyHolds(page);
  // The refusal is reported on the console; nothing else is.
  assert.ok(errors.every((e) => /Content Security Policy/.test(e)), errors.join('\n'));
  await closePage(page);
});
