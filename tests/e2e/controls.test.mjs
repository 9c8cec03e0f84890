// The page loads without console errors; play, pause, one step, the
// keyboard shortcuts and "run N steps" drive the learner.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, steps, runSteps, shot, text, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

test('the page loads the default eq16 experiment without console errors', async () => {
  const { page, errors } = await open(env.browser, env.base);
  assert.match(await text(page, '#about-what'), /^eq16 · nested · seed 1/);
  assert.equal(await steps(page), 0);
  assert.match(page.url(), /#v1\./, 'the hash holds the experiment from the start');
  assert.equal(await page.locator('#message').isVisible(), false);
  await shot(page, 'load');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('play runs steps, pause stops them, step takes exactly one', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.selectOption('#speed', 'fast');
  await page.click('#play');
  assert.equal(await text(page, '#play'), 'Pause');
  await page.waitForFunction(() => window.playground.experiment.handle.steps() > 500);
  await page.click('#play');
  assert.equal(await text(page, '#play'), 'Play');
  const paused = await steps(page);
  assert.ok(paused > 500, `played ${paused} steps`);
  await page.waitForTimeout(300);
  assert.equal(await steps(page), paused, 'paused means no steps');
  await page.click('#step');
  await page.waitForFunction((n) => document.querySelector('#stat-steps').value.replace(/\D/g, '') === String(n), paused + 1);
  assert.ok((await page.locator('#stack li').count()) >= 1, 'the call stack shows at least the last primitive');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('space toggles play and → steps once; run N takes exactly N steps', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.locator('body').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => document.querySelector('#stat-steps').value === '2');
  await page.keyboard.press('Space');
  assert.equal(await page.evaluate(() => window.playground.runner.playing), true);
  await page.keyboard.press('Space');
  assert.equal(await page.evaluate(() => window.playground.runner.playing), false);
  const n = await page.evaluate(() => window.playground.experiment.handle.steps());
  await runSteps(page, 50_000);
  assert.equal(await steps(page), n + 50_000);
  assert.match(await text(page, '#about-checksum'), /^[0-9a-f]{16}$/);
  await page.selectOption('#speed', 'max');
  await page.click('#play');
  await page.waitForTimeout(1000);
  await page.click('#play');
  assert.ok(await steps(page) > n + 200_000, 'max speed runs many steps a second');
  // The hierarchy of Fig. 8a is visible in the call stack after training.
  await shot(page, 'after-training');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('reset learner goes back to step 0; a new seed starts a new run', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 1000);
  await page.click('#reset-learner');
  await page.waitForFunction(() => document.querySelector('#stat-steps').value === '0');
  await page.fill('#seed', '42');
  await page.locator('#seed').dispatchEvent('change');
  await page.waitForFunction(() => document.querySelector('#about-what').textContent.includes('seed 42'));
  await page.click('#new-seed');
  // A fresh seed can begin with the digits 42 (about 1 in 90 do), so match the whole number.
  await page.waitForFunction(() => document.querySelector('#seed').value !== '42');
  const fresh = await page.inputValue('#seed');
  assert.match(fresh, /^\d+$/);
  await page.waitForFunction((s) => new RegExp(`seed ${s}(?!\\d)`).test(document.querySelector('#about-what').textContent), fresh);
  assert.deepEqual(errors, []);
  await closePage(page);
});
