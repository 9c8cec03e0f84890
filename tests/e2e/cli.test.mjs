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

test('a link gives the same run in the page and in `nestedq run --link`', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const link = await p0.evaluate(async () => {
    const m = await import('/pkg/nestedq.js');
    await m.default();
    const c = JSON.parse(m.presetJson('transfer'));
    c.seed = 2026;
    c.phases[0].steps = 15_000;
    c.phases[1].steps = 15_000;
    return m.encodeLink(JSON.stringify(c));
  });
  await closePage(p0);

  const { page, errors } = await open(env.browser, `${env.base}#${link}`);
  await runSteps(page, 30_000);
  const shown = await about(page);

  const out = execFileSync(...cliCommand('run', '--link', link, '--json'), {
    cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'],
  });
  const cli = JSON.parse(out);
  assert.equal(cli.steps, 30_000);
  assert.equal(shown.checksum, cli.checksum, 'same checksum natively and in the page');
  assert.deepEqual(errors, []);
  await closePage(page);
});

// A world of more than 128 choices (masks of more than two words) and more
// than 64 cells (rows only for the states it can produce): `four-rooms`.
test('a four-rooms link replays in the page to the checksum of `nestedq run --link`', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const link = await p0.evaluate(async () => {
    const m = await import('/pkg/nestedq.js');
    await m.default();
    const c = JSON.parse(m.presetJson('four-rooms'));
    c.seed = 11;
    c.phases[0].steps = 20_000;
    return m.encodeLink(JSON.stringify(c));
  });
  await closePage(p0);

  const { page, errors } = await open(env.browser, `${env.base}#${link}`);
  await runSteps(page, 20_000);
  const shown = await about(page);
  const out = execFileSync(...cliCommand('run', '--link', link, '--json'), {
    cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'],
  });
  const cli = JSON.parse(out);
  assert.equal(cli.steps, 20_000);
  assert.equal(shown.checksum, cli.checksum, 'same checksum natively and in the page');
  assert.deepEqual(errors, []);
  await closePage(page);
});
