// Runs the browser tests (tests/e2e/, `make test-e2e`) with one Chromium,
// one dev server (www/) and one static server (site/ under a sub-path) for
// every file, instead of a browser and a server per file, and N files at
// once. The endpoints reach the files through NESTEDQ_E2E_BROWSER,
// NESTEDQ_E2E_BASE and NESTEDQ_E2E_SITE (tests/e2e/helpers.mjs); each test
// opens its own pages.
//   node scripts/e2e.mjs [--concurrency N] [file ...]   (default: every file)
// E2E_CONCURRENCY sets N too (default 1: a file keeps about 1.7 of two
// cores busy, so files at once only contend; the Makefile has the figures).
// The files in ALONE measure the page's speed, so they run after the
// others, one at a time, with the machine to themselves.
import { spawn } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { basename, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { browserServer, devServer, siteServer } from '../tests/e2e/helpers.mjs';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const args = process.argv.slice(2);
let concurrency = process.env.E2E_CONCURRENCY ?? '1';
const i = args.indexOf('--concurrency');
if (i >= 0) [, concurrency] = args.splice(i, 2);
if (!/^[1-9]\d*$/.test(concurrency)) {
  console.error(`--concurrency: must be a positive integer, got ${concurrency}`);
  process.exit(2);
}
const ALONE = ['controls.test.mjs']; // "max speed runs many steps a second"
const files = args.length ? args : readdirSync(join(ROOT, 'tests/e2e')).filter((f) => f.endsWith('.test.mjs')).sort().map((f) => `tests/e2e/${f}`);
const together = files.filter((f) => !ALONE.includes(basename(f)));
const alone = files.filter((f) => ALONE.includes(basename(f)));

/** node --test over `list`, `n` files at once; its exit code. */
function run(list, n, env) {
  const child = spawn(process.execPath, ['--test', `--test-concurrency=${n}`, ...list], { cwd: ROOT, env, stdio: 'inherit' });
  const forward = (sig) => child.kill(sig);
  for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, forward);
  return new Promise((ok) => child.on('exit', (c, sig) => {
    for (const s of ['SIGINT', 'SIGTERM']) process.off(s, forward);
    ok(c ?? (sig ? 1 : 0));
  }));
}

const started = [];
async function stop() {
  for (const s of started.reverse()) await s.close().catch(() => {});
}

let code = 1;
try {
  const browser = await browserServer();
  started.push(browser);
  const dev = await devServer();
  started.push(dev);
  const env = { ...process.env, NESTEDQ_E2E_BROWSER: browser.wsEndpoint(), NESTEDQ_E2E_BASE: dev.base };
  // Without site/ (no `make site` yet) the files on site/ say so themselves.
  if (existsSync(join(ROOT, 'site', 'index.html'))) {
    const site = await siteServer();
    started.push(site);
    env.NESTEDQ_E2E_SITE = site.base;
  }
  code = together.length ? await run(together, concurrency, env) : 0;
  if (alone.length) code = Math.max(code, await run(alone, 1, env));
} catch (e) {
  console.error(`scripts/e2e.mjs: ${e.stack ?? e}`);
} finally {
  await stop();
}
process.exit(code);
