// The learner panel's shared-experience select, its "a completion is shared"
// select and the stratification checkbox (docs/DESIGN.md §8): each edits
// the running learner live, the share link following; back at their
// paper values, a version-2 link names share and share_across_completion
// (left out they would mean the recommended learner's) and leaves stratification out.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, steps, linked } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const learner = (page) => page.evaluate(() => window.playground.experiment.config.learner);

test('shared experience and stratification are set live and travel in the link', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 1000);
  assert.equal(await page.locator('#learner-share').inputValue(), 'off');
  assert.equal(await page.locator('#learner-stratify').isChecked(), false);

  await page.selectOption('#learner-share', 'spatial');
  await page.waitForFunction(() => window.playground.experiment.config.learner.share === 'spatial');
  assert.equal((await linked(page)).learner.share, 'spatial');
  // Sharing across completions: with every skill when absent, a select that
  // only means something while sharing is on; each value travels in the link.
  assert.equal(await page.locator('#learner-share-across-completion').inputValue(), 'true');
  assert.equal(await page.locator('#learner-share-across-completion').isEnabled(), true);
  // A version-2 link names it (left out, it would mean the recommended "terminal").
  assert.equal((await linked(page)).version, 2);
  assert.equal((await linked(page)).learner.share_across_completion, true);
  for (const [option, value] of [['false', false], ['terminal', 'terminal']]) {
    await page.selectOption('#learner-share-across-completion', option);
    await page.waitForFunction((v) => window.playground.experiment.config.learner.share_across_completion === v, value);
    assert.equal((await linked(page)).learner.share_across_completion, value, option);
  }
  await page.selectOption('#learner-share-across-completion', 'true');
  await page.waitForFunction(() => (window.playground.experiment.config.learner.share_across_completion ?? true) === true);
  assert.equal((await linked(page)).learner.share_across_completion, true, 'with every skill again');
  await page.check('#learner-stratify');
  await page.waitForFunction(() => window.playground.experiment.config.learner.stratify != null);
  // An empty rule takes the engine's defaults.
  assert.deepEqual((await linked(page)).learner.stratify, { window: 50, reach: 0.9, keep: 0.5 });
  assert.equal(await steps(page), 1000, 'live: the learner is kept');
  await runSteps(page, 1000);

  await page.uncheck('#learner-stratify');
  await page.selectOption('#learner-share', 'off');
  await page.waitForFunction(() => (window.playground.experiment.config.learner.share ?? 'off') === 'off');
  const l = (await linked(page)).learner;
  // Off: named in a version-2 link (left out, sharing would be on), stratification left out.
  assert.equal(l.share, 'off', JSON.stringify(l));
  assert.equal('stratify' in l, false, `stratification off: left out of the link, got ${JSON.stringify(l)}`);
  assert.equal((await learner(page)).stratify ?? null, null);
  assert.equal(await page.locator('#learner-share-across-completion').isDisabled(), true, 'sharing off: nothing to cross');
  assert.deepEqual(errors, []);
});
