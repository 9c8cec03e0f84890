// Runs the browser tests (tests/e2e/, `make test-e2e`) with one Chromium,
// one dev server (www/) and one static server (site/ under a sub-path) for
// every file, instead of a browser and a server per file, and several files
// at once. The endpoints reach the files through NESTEDQ_E2E_BROWSER,
// NESTEDQ_E2E_BASE and NESTEDQ_E2E_SITE (tests/e2e/helpers.mjs); each test
// still opens its own browser context.
//   node scripts/e2e.mjs [--concurrency N] [file ...]   (default: every file)
// E2E_CONCURRENCY sets N too (default 3: most files wait on the page more
// than they compute, so three fit two cores).
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { browserServer, devServer, siteServer } from '../tests/e2e/helpers.mjs';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const args = process.argv.slice(2);
let concurrency = process.env.E2E_CONCURRENCY ?? '3';
const i = args.indexOf('--concurrency');
if (i >= 0) [, concurrency] = args.splice(i, 2);
if (!/^[1-9]\d*$/.test(concurrency)) {
  console.error(`--concurrency: must be a positive integer, got ${concurrency}`);
  process.exit(2);
}
const files = args.length ? args : ['tests/e2e/'];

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
  const child = spawn(process.execPath, ['--test', `--test-concurrency=${concurrency}`, ...files], { cwd: ROOT, env, stdio: 'inherit' });
  for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, () => child.kill(sig));
  code = await new Promise((ok) => child.on('exit', (c, sig) => ok(c ?? (sig ? 1 : 0))));
} catch (e) {
  console.error(`scripts/e2e.mjs: ${e.stack ?? e}`);
} finally {
  await stop();
}
process.exit(code);
