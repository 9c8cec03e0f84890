// The published page (site/, on a plain static server under a sub-path) on
// a phone: 390 × 844 CSS pixels, touch, a mobile viewport. Nothing is wider
// than the screen, and play, step, the editors and the views work by touch;
// values the desktop shows on hover show on tap.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, open, runSteps, shot, text, PHONE, closePage } from './helpers.mjs';

let env;
before(async () => { env = await startSite(); });
after(async () => { await env.close(); });

/** Taps `locator` at the fractions (fx, fy) of its box, scrolled into view first. */
async function tapAt(page, locator, fx, fy) {
  await locator.scrollIntoViewIfNeeded();
  const b = await locator.boundingBox();
  await page.touchscreen.tap(b.x + b.width * fx, b.y + b.height * fy);
}

/** The page point at (fx, fy) of a 5 × 3 grid canvas' cell `cell` (numbered from the bottom-left). */
function cellPoint(box, cell, width = 5, height = 3) {
  const col = cell % width;
  const rowFromTop = height - 1 - Math.floor(cell / width);
  return { x: box.x + ((col + 0.5) / width) * box.width, y: box.y + ((rowFromTop + 0.5) / height) * box.height };
}

test('at 390 × 844 nothing scrolls sideways, and play, step, editors and views work by touch', async () => {
  const { page, errors, context, close } = await open(env.browser, env.base, { device: PHONE });
  const fits = () => page.evaluate(() => ({ width: innerWidth, scroll: document.scrollingElement.scrollWidth }));
  // A phone browser widens the layout to the widest content, so the screen
  // width itself must hold: the layout stays 390 px and nothing scrolls.
  assert.deepEqual(await fits(), { width: 390, scroll: 390 }, 'no horizontal overflow on load');

  // Play and pause by tapping, then one step.
  await page.tap('#play');
  assert.equal(await text(page, '#play'), 'Pause');
  await page.waitForFunction(() => window.playground.experiment.handle.steps() > 500);
  // While playing, nothing above the button changes height, so it stays under the finger.
  const ys = await page.evaluate(async () => {
    const out = [];
    for (let k = 0; k < 12; k++) {
      out.push(Math.round(document.querySelector('#play').getBoundingClientRect().y));
      await new Promise((ok) => setTimeout(ok, 60));
    }
    return out;
  });
  assert.equal(new Set(ys).size, 1, `the play button stays put while playing (y: ${ys})`);
  await page.tap('#play');
  assert.equal(await text(page, '#play'), 'Play');
  const before = await page.evaluate(() => window.playground.experiment.handle.steps());
  await page.tap('#step');
  assert.equal(await page.evaluate(() => window.playground.experiment.handle.steps()), before + 1);
  await runSteps(page, 20_000);

  // The world editor: a tap cycles a cell (white → blue panel), a touch drag moves a panel.
  const panels = (i) => page.evaluate((k) => window.playground.experiment.config.world.configurations[k].panels, i);
  const grid = page.locator('#config-grids canvas[data-configuration="0"]');
  await tapAt(page, grid, 0.5, 0.5 / 3); // cell 12, white in World1
  assert.deepEqual((await panels(0)).find((p) => p.cell === 12), { cell: 12, colour: 'blue' }, 'a tap puts a blue panel on cell 12');
  const box = await grid.boundingBox();
  const from = cellPoint(box, 12);
  const to = cellPoint(box, 7);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
  for (let k = 1; k <= 5; k++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + ((to.x - from.x) * k) / 5, y: from.y + ((to.y - from.y) * k) / 5 }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  const moved = await panels(0);
  assert.deepEqual([moved.some((p) => p.cell === 12), moved.find((p) => p.cell === 7)], [false, { cell: 7, colour: 'blue' }], 'a touch drag moved the panel from 12 to 7');

  // The rule editor: a field by touch (a tap focuses it, the edit applies).
  const reward = page.getByLabel('rule 1 reward');
  await reward.scrollIntoViewIfNeeded();
  await reward.tap();
  await reward.fill('3');
  await reward.blur();
  assert.equal(await page.evaluate(() => window.playground.experiment.rules.rules[0].reward), 3);

  // The heatmap: a tap shows the value under the finger (the desktop's hover).
  await tapAt(page, page.locator('#heatmap-canvas'), 0.9, (9.5 * 11) / (26 * 11));
  assert.match(await text(page, '#heatmap-tip'), /^Q9 Find blue panel · steps .* · (performance −?\d|not used)/);

  // An SVG chart: tapping a bar of B shows its title, as hovering does.
  const bar = page.locator('#bu-chart rect').nth(9);
  await bar.scrollIntoViewIfNeeded();
  await bar.tap();
  assert.ok(await page.locator('#tap-tip').isVisible());
  assert.match(await text(page, '#tap-tip'), /^Q9 Find blue panel: B = /);

  // The structure graph: a tap on a skill (other than Q9, traced by default) selects it for the trace.
  const node = page.locator('#structure-graph .node.skill:not([data-choice="9"])').first();
  await node.scrollIntoViewIfNeeded();
  const skill = await node.getAttribute('data-choice');
  await node.tap();
  await page.waitForFunction((u) => document.querySelector('#trace-summary').textContent.startsWith(`Q${u} `), skill);

  assert.deepEqual(await fits(), { width: 390, scroll: 390 }, 'no horizontal overflow after training and editing');
  await shot(page, 'phone');
  assert.deepEqual(errors, []);
  await close();
});

test('at 390 × 844 a 16 × 16 world fits the screen and its editor takes a tap on the right cell', async () => {
  // The link, made by the published engine (under the sub-path, so imported relative to the page).
  const { page: p0 } = await open(env.browser, env.base);
  const hash = await p0.evaluate(async () => {
    const m = await import(new URL('pkg/nestedq.js', location.href));
    await m.default();
    const c = JSON.parse(m.presetJson('eq16'));
    c.world.width = 16;
    c.world.height = 16;
    c.world.configurations[0].panels = [{ cell: 0, colour: 'green' }, { cell: 255, colour: 'blue' }];
    c.world.configurations[1].panels = [{ cell: 0, colour: 'blue' }, { cell: 255, colour: 'green' }];
    return '#' + m.encodeLink(JSON.stringify(c));
  });
  await closePage(p0);
  const { page, errors, close } = await open(env.browser, env.base + hash, { device: PHONE });
  const view = await page.evaluate(() => window.playground.experiment.handle.worldView());
  assert.deepEqual([view.width, view.height], [16, 16], 'the link opens its world');
  assert.deepEqual(await page.evaluate(() => ({ width: innerWidth, scroll: document.scrollingElement.scrollWidth })), { width: 390, scroll: 390 }, 'no horizontal overflow');
  // A tap on cell 17 (second column of the second row from the bottom), white in World1, puts a blue panel there.
  const grid = page.locator('#config-grids canvas[data-configuration="0"]');
  await tapAt(page, grid, 1.5 / 16, 1 - 1.5 / 16);
  const panels = await page.evaluate(() => window.playground.experiment.config.world.configurations[0].panels);
  assert.deepEqual(panels.find((p) => p.cell === 17), { cell: 17, colour: 'blue' }, `a tap put a blue panel on cell 17: ${JSON.stringify(panels)}`);
  const b = await grid.boundingBox();
  assert.ok(b.width / 16 >= 20, `a cell of the editor is ${b.width / 16} px wide, enough for a finger`);
  assert.deepEqual(errors, []);
  await close();
});
