// The engine's version on the page and in its links (issue 10): the footer
// names the crate version and commit, the same as `nestedq --version`; a
// share link carries the engine's tag after `~`, outside the configuration;
// a link made by another engine opens the same experiment, with a note that
// its run may differ; an untagged (older) link opens as before, silently.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { start, open, runSteps, about, text, value, cliCommand, closePage } from './helpers.mjs';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const config = (page) => page.evaluate(() => window.playground.experiment.handle.configJson());

test('the page names its engine, as the CLI does, and its links carry the tag', async () => {
  const { page, errors } = await open(env.browser, env.base);
  const v = await page.evaluate(() => window.playground.experiment.engineVersion());
  assert.match(v.crate, /^\d+\.\d+\.\d+/);
  assert.match(v.commit, /^([0-9a-f]{4,40}|unknown)$/);
  assert.equal(v.tag, `${v.crate}+${v.commit}`);
  assert.equal(await text(page, '#engine-version'), `nestedq ${v.crate} (commit ${v.commit})`);
  const cli = execFileSync(...cliCommand('--version'), { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  assert.equal(cli.trim(), `nestedq ${v.tag}`, 'the page and the CLI are the same build');
  assert.ok((await value(page, '#share-link')).endsWith(`~${v.tag}`), 'the link ends with the engine tag');
  assert.ok(page.url().endsWith(`~${v.tag}`));
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a link from another engine says so; an untagged one opens as before', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  await p0.selectOption('#preset', 'routes');
  await p0.click('#load-preset');
  await p0.waitForFunction(() => document.querySelector('#about-what').textContent.startsWith('routes'));
  const link = p0.url();
  const tag = await p0.evaluate(() => window.playground.experiment.engineVersion().tag);
  const body = link.slice(0, link.lastIndexOf('~'));
  await runSteps(p0, 3000);
  const here = await about(p0);
  const want = await config(p0);

  const other = await open(env.browser, `${body}~0.0.1+0000000`);
  assert.ok(await other.page.locator('#message.info').isVisible(), 'a note is shown');
  assert.match(await text(other.page, '#message-text'), new RegExp(`^This link was made by engine 0\\.0\\.1\\+0000000; this page runs ${tag.replace(/[.+]/g, '\\$&')}\\. .*may differ`));
  assert.equal(await config(other.page), want, 'the same experiment');
  await other.page.waitForTimeout(4500);
  assert.ok(await other.page.locator('#message.info').isVisible(), 'the note stays until dismissed');
  await runSteps(other.page, 3000);
  assert.deepEqual(await about(other.page), here, 'the tag changes no run and no checksum');

  const old = await open(env.browser, body);
  assert.equal(await old.page.locator('#message').isVisible(), false, 'an untagged link opens without a note');
  assert.equal(await config(old.page), want);

  const bad = await open(env.browser, `${body}~<b>x</b>`);
  assert.match(await text(bad.page, '#message-text'), /^This link could not be opened: link: has a malformed engine tag/);
  for (const o of [other, old, bad]) assert.deepEqual(o.errors, []);
  for (const o of [other, old, bad]) await o.close();
  await closePage(p0);
});
