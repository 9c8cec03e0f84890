// Export and import: a saved snapshot re-opens at the same step and
// continues exactly; a damaged snapshot is refused with a message; the CSV
// and PNG exports download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { start, open, runSteps, about, shot, text, ARTIFACTS, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

test('a snapshot exported from one page continues exactly in another', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.click('#compare-flat');
  await runSteps(page, 30_000);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#export-snapshot')]);
  assert.match(dl.suggestedFilename(), /^nestedq-eq16-seed1-step30000\.snapshot\.json$/);
  const file = `${ARTIFACTS}snapshot.json`;
  await dl.saveAs(file);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const csvFile = `${ARTIFACTS}performance.csv`;
  await csv.saveAs(csvFile);
  assert.match(readFileSync(csvFile, 'utf8'), /^step_from,step_to,Q0,Q1,/);
  const [png] = await Promise.all([page.waitForEvent('download'), page.locator('#reward-plot').getByText('PNG').click()]);
  assert.equal(png.suggestedFilename(), 'reward-per-step.png');
  await runSteps(page, 10_000);
  const original = await about(page);

  const other = await open(env.browser, env.base);
  await other.page.setInputFiles('#import-snapshot', file);
  await other.page.waitForFunction(() => window.playground.experiment.handle.steps() === 30000);
  assert.match(await text(other.page, '#about-what'), /eq16 · nested \+ flat · seed 1/);
  await runSteps(other.page, 10_000);
  assert.deepEqual(await about(other.page), original, 'same step, reward sum and checksum');

  const bad = `${ARTIFACTS}bad-snapshot.json`;
  writeFileSync(bad, readFileSync(file, 'utf8').replace('"version"', '"versio"'));
  await other.page.setInputFiles('#import-snapshot', bad);
  await other.page.waitForSelector('#message.error');
  assert.match(await text(other.page, '#message-text'), /^This snapshot could not be opened: .*The current run is unchanged\.$/);
  assert.deepEqual(await about(other.page), original);
  await shot(other.page, 'snapshot-imported');
  assert.deepEqual(errors, []);
  assert.deepEqual(other.errors, []);
  await closePage(page);
  await other.close();
});
