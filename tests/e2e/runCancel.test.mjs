// "Run N" is visible and stoppable (issue 10): a long run shows its progress
// and the time left, "Cancel" stops it mid-way and the steps taken stay —
// the same run as taking exactly that many steps in a fresh page — and a
// new grid size or learner kind drops a pending run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, about, steps, text, presetConfig, linkFor, worldOf, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const handleSteps = (page) => page.evaluate(() => window.playground.experiment.handle.steps());

test('a long Run shows its progress and time left; Cancel keeps the steps done', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const hash = await linkFor(p0, worldOf(await presetConfig(p0, 'eq16'), 8, 8));
  await closePage(p0);

  const { page, errors } = await open(env.browser, env.base + hash);
  assert.ok(await page.locator('#run-progress-row').isHidden(), 'no progress while idle');
  await page.fill('#run-n', '5000000');
  await page.click('#run-n-button');
  await page.waitForFunction(() => /about \d+ (s|min)/.test(document.querySelector('#run-progress-text').textContent));
  assert.ok(await page.locator('#run-progress-row').isVisible());
  assert.match(await text(page, '#run-progress-text'), /^[\d\u2009]+ of 5\u2009000\u2009000 steps \(\d+ %\) · about /);
  assert.equal(await page.locator('#run-n-button').isDisabled(), true);
  const bar = await page.$eval('#run-progress', (p) => [p.value, p.max]);
  assert.ok(bar[0] > 0 && bar[1] === 5_000_000, `the bar stands at ${bar}`);
  await page.click('#run-cancel');
  await page.waitForFunction(() => !window.playground.runner.busy);
  const kept = await handleSteps(page);
  assert.ok(kept > 0 && kept < 5_000_000, `cancelled mid-way at ${kept}`);
  await page.waitForTimeout(400);
  assert.equal(await handleSteps(page), kept, 'nothing runs after Cancel');
  assert.ok(await page.locator('#run-progress-row').isHidden(), 'the progress is gone');
  assert.equal(await text(page, '#run-n-button'), 'Run');
  await page.waitForFunction((k) => Number(document.querySelector('#stat-steps').value.replace(/\D/g, '')) === k, kept);
  await page.waitForFunction(() => /^[0-9a-f]{16}$/.test(document.querySelector('#about-checksum').textContent));
  const cancelled = await about(page);

  // The steps that ran are an ordinary run of that many steps.
  const fresh = await open(env.browser, env.base + hash);
  await runSteps(fresh.page, kept);
  assert.deepEqual(await about(fresh.page), cancelled, 'same steps, reward sum and checksum as running exactly that many');
  // And Run goes on from there.
  await runSteps(page, 1000);
  assert.equal(await steps(page), kept + 1000);
  assert.deepEqual(errors, []);
  assert.deepEqual(fresh.errors, []);
  await closePage(page);
  await fresh.close();
});

test('a new grid size or learner kind drops a pending Run', async () => {
  const { page, errors } = await open(env.browser, env.base);
  const long = async () => {
    await page.fill('#run-n', '50000000');
    await page.click('#run-n-button');
    await page.waitForFunction(() => window.playground.runner.busy && window.playground.experiment.handle.steps() > 0);
  };
  await long();
  await page.fill('#grid-width', '4');
  await page.click('#grid-apply');
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().width === 4);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.playground.runner.busy), false, 'the run for the old grid is dropped');
  assert.equal(await handleSteps(page), 0, 'the new run has not stepped');
  assert.ok(await page.locator('#run-progress-row').isHidden());
  await long();
  await page.selectOption('#learner-kind', 'flat');
  await page.waitForFunction(() => !window.playground.experiment.handle.isNested());
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.playground.runner.busy), false, 'the run for the old learner is dropped');
  assert.equal(await handleSteps(page), 0);
  assert.equal(await text(page, '#run-n-button'), 'Run');
  assert.deepEqual(errors, []);
  await closePage(page);
});
