// Share links: the copied link reproduces the run in a fresh page, step for
// step; a bad link says what is wrong and falls back to eq16, which plays.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, about, shot, text, value, steps, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

test('a copied link opens the same experiment and gives the same run', async () => {
  const { page, errors } = await open(env.browser, env.base, { permissions: ['clipboard-read', 'clipboard-write'] });
  await page.selectOption('#preset', 'routes');
  await page.click('#load-preset');
  await page.fill('#seed', '7');
  await page.locator('#seed').dispatchEvent('change');
  await page.waitForFunction(() => document.querySelector('#about-what').textContent.startsWith('routes'));
  await page.click('#copy-link');
  const link = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(link, await value(page, '#share-link'));
  assert.equal(link, page.url(), 'the address bar holds the same link');
  await runSteps(page, 20_000);
  const here = await about(page);
  const config = await page.evaluate(() => window.playground.experiment.handle.configJson());

  const fresh = await open(env.browser, link);
  assert.equal(await fresh.page.evaluate(() => window.playground.experiment.handle.configJson()), config);
  assert.match(await text(fresh.page, '#about-what'), /^routes · nested · seed 7/);
  await runSteps(fresh.page, 20_000);
  assert.deepEqual(await about(fresh.page), here, 'same steps, reward sum and checksum');
  await shot(fresh.page, 'link-reopened');
  assert.deepEqual(errors, []);
  assert.deepEqual(fresh.errors, []);
  await closePage(page);
  await fresh.close();
});

test('the copy button falls back to selecting the link without clipboard access', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.evaluate(() => { Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new Error('denied')) } }); });
  await page.click('#copy-link');
  await page.waitForSelector('#message.info');
  assert.match(await text(page, '#message-text'), /Ctrl\+C/);
  const selected = await page.evaluate(() => { const f = document.querySelector('#share-link'); return f.value.slice(f.selectionStart, f.selectionEnd); });
  assert.equal(selected, page.url());
  assert.deepEqual(errors, []);
  await closePage(page);
});

const BAD = {
  malformed: ['#v1.@@not-base64@@', /link: is truncated or mistyped/],
  truncated: null, // filled in from a real link below
  'future version': ['#v9.AAAA', /newer playground \(link version 9/],
  oversized: ['#v1.' + 'A'.repeat(70_000), /at most 65536/],
  'no version': ['#hello', /has no version/],
};

test('bad links say what is wrong, fall back to eq16 and still play', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const good = new URL(p0.url()).hash;
  await closePage(p0);
  BAD.truncated = [good.slice(0, Math.floor(good.length / 2)), /^This link could not be opened: link: /];
  for (const [name, [hash, pattern]] of Object.entries(BAD)) {
    const { page, errors } = await open(env.browser, env.base + hash);
    const msg = await text(page, '#message-text');
    assert.ok(await page.locator('#message.error').isVisible(), `${name}: the message is visible`);
    assert.match(msg, /^This link could not be opened: link: /, name);
    assert.match(msg, pattern, name);
    assert.match(msg, /Showing the default eq16 experiment instead/, name);
    assert.match(await text(page, '#about-what'), /^eq16 · nested/, `${name}: eq16 is loaded`);
    if (name === 'future version') await shot(page, 'bad-link');
    await page.click('#step');
    await runSteps(page, 1000);
    assert.equal(await steps(page), 1001, `${name}: the page still plays`);
    assert.deepEqual(errors, [], name);
    await closePage(page);
  }
});
