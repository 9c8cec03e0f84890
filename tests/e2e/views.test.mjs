// The analysis views after training eq16: the structure graph puts Q9 and
// Q10 under the top level (Fig. 8a), a skill's trace reads like Tables 1–4,
// the heatmap answers hovering, Fig. 7's bottom-up peak shows at the start.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, shot, text, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

test('after training, the hierarchy, traces, heatmap and B show what the paper shows', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.click('#compare-flat');
  await runSteps(page, 300_000);
  await page.waitForSelector('#structure-graph .node[data-choice="9"]');
  const topChildren = await page.evaluate(() => window.playground.experiment.handle.structure(2000).edges.filter((e) => e.parent === null).map((e) => e.child));
  assert.ok(topChildren.includes(9) && topChildren.includes(10), `the top level calls Q9 and Q10 (${topChildren})`);
  await page.click('#structure-graph .node[data-choice="10"]');
  await page.waitForFunction(() => document.querySelector('#trace-table tbody tr td.cmd')?.textContent === '-> Q10');
  assert.match(await text(page, '#trace-summary'), /^Q10 Find green panel \(World1, start 10, green light\): reached/);
  assert.ok((await page.locator('#trace-table tbody tr').count()) >= 3);
  const box = await page.locator('#heatmap-canvas').boundingBox();
  await page.locator('#heatmap-canvas').scrollIntoViewIfNeeded();
  const hb = await page.locator('#heatmap-canvas').boundingBox();
  await page.mouse.move(hb.x + hb.width * 0.9, hb.y + 9.5 * 11);
  assert.match(await text(page, '#heatmap-tip'), /^Q9 Find blue panel · steps/);
  assert.ok(box.height > 200);
  await page.locator('#bottom-up').getByText('start state').click();
  assert.match(await text(page, '#bu-note'), /Q9 Find blue panel/);
  assert.ok(await page.locator('#reward-uplot canvas').count() === 1, 'the reward curve is a uPlot');
  assert.match(await text(page, '#about-what'), /nested \+ flat/);
  await shot(page, 'views-after-training');
  assert.deepEqual(errors, []);
  await closePage(page);
});
