// The page and the native CLI run the same experiment bit for bit: a link
// opened in the page and `nestedq run --link` give the same checksum after
// the same steps (both phases of `transfer`, so the phase switch is covered).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { start, open, runSteps, about, cliCommand, closePage } from './helpers.mjs';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

/**
 * The link of preset `name` with `seed` and each phase's `steps`, run in the
 * page and by `nestedq run --link`: both checksums.
 */
async function pageAndCli(name, seed, steps) {
  const { page: p0 } = await open(env.browser, env.base);
  const link = await p0.evaluate(async ({ name, seed, steps }) => {
    const m = await import('/pkg/nestedq.js');
    await m.default();
    const c = JSON.parse(m.presetJson(name));
    c.seed = seed;
    c.phases.forEach((p, i) => { p.steps = steps[i]; });
    return m.encodeLink(JSON.stringify(c));
  }, { name, seed, steps });
  await closePage(p0);

  const total = steps.reduce((a, b) => a + b, 0);
  const { page, errors } = await open(env.browser, `${env.base}#${link}`);
  await runSteps(page, total);
  const shown = await about(page);
  const out = execFileSync(...cliCommand('run', '--link', link, '--json'), {
    cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'],
  });
  const cli = JSON.parse(out);
  assert.equal(cli.steps, total);
  assert.deepEqual(errors, []);
  await closePage(page);
  return { page: shown.checksum, cli: cli.checksum };
}

test('a link gives the same run in the page and in `nestedq run --link`', async () => {
  const sums = await pageAndCli('transfer', 2026, [15_000, 15_000]);
  assert.equal(sums.page, sums.cli, 'same checksum natively and in the page');
});

// A world of more than 128 choices (masks of more than two words) and more
// than 64 cells (rows only for the states it can produce): `four-rooms`.
test('a four-rooms link replays in the page to the checksum of `nestedq run --link`', async () => {
  const sums = await pageAndCli('four-rooms', 11, [20_000]);
  assert.equal(sums.page, sums.cli, 'same checksum natively and in the page');
});
