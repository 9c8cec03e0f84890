// Walls (issue 9 item 3, issue 10): the rooms preset's wall is drawn in the
// world view, the world editor and the policy map, and the trace route
// keeps off it; the editor's wall mode toggles a wall live and the share
// link carries it; a wall on the start cell is refused naming world.walls;
// a wall added to a version-1 experiment makes it version 2; a click on a
// wall cannot put the animat there.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, steps, text, shot, versionOneLinkFor, linked, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const ROOMS_WALLS = [4, 12, 20, 36, 44, 52, 60];


/** The wall colour the page draws with, as [r, g, b]. */
const wallColour = (page) => page.evaluate(async () => {
  const { WALL } = await import('/js/grid.js');
  return [1, 3, 5].map((i) => parseInt(WALL.slice(i, i + 2), 16));
});

/** The colour of `cell`'s lower-right part (clear of its number, the start mark and the animat's centre) on the canvas `sel`. */
const cellColour = (page, sel, cell) => page.evaluate(([s, c]) => {
  const canvas = document.querySelector(s);
  const w = window.playground.experiment.config.world;
  const [cw, ch] = [canvas.width / w.width, canvas.height / w.height];
  const [col, row] = [c % w.width, Math.floor(c / w.width)];
  const d = canvas.getContext('2d').getImageData(Math.floor((col + 0.85) * cw), Math.floor((w.height - 1 - row + 0.85) * ch), 1, 1).data;
  return [d[0], d[1], d[2]];
}, [sel, cell]);

/** Page coordinates of `cell`'s centre on the element `locator` (a width × height grid). */
async function cellPoint(locator, cell, width, height) {
  const box = await locator.boundingBox();
  const [col, row] = [cell % width, Math.floor(cell / width)];
  return [box.x + ((col + 0.5) * box.width) / width, box.y + ((height - 1 - row + 0.5) * box.height) / height];
}

async function loadPreset(page, name) {
  await page.selectOption('#preset', name);
  await page.click('#load-preset');
  await page.waitForFunction((n) => document.querySelector('#about-what').textContent.startsWith(n), name);
}

test('the rooms walls are drawn in the world view, the editor and the policy map; the trace keeps off them', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await loadPreset(page, 'rooms');
  await runSteps(page, 3000);
  const wall = await wallColour(page);
  const canvases = ['#world-canvas', '#config-grids canvas[data-configuration="0"]', '#config-grids canvas[data-configuration="1"]', '#policy-canvas'];
  for (const sel of canvases) {
    await page.waitForFunction((s) => document.querySelector(s)?.dataset.walls === '4 12 20 36 44 52 60', sel);
    for (const c of ROOMS_WALLS) assert.deepEqual(await cellColour(page, sel, c), wall, `${sel}: cell ${c} is drawn as a wall`);
    for (const c of [28, 3, 5, 59]) assert.notDeepEqual(await cellColour(page, sel, c), wall, `${sel}: free cell ${c} is not`);
  }
  assert.match(await page.locator('#world-canvas').getAttribute('title'), /Dark cells are walls \(7: 4, 12, 20, 36, 44, 52, 60\)/);
  assert.match(await page.locator('#walls-note').textContent(), /^Walls \(7, shared by every configuration\): 4, 12, 20, 36, 44, 52, 60\./);
  // The route drawn on the policy map is the engine's trace, which never enters a wall.
  const route = await page.evaluate(() => {
    const exp = window.playground.experiment;
    const skill = Number(document.querySelector('#detail-skill input:checked')?.dataset.choice ?? NaN);
    return exp.trace(skill, Number(document.querySelector('#detail-configuration').value), Number(document.querySelector('#detail-start').value), Number(document.querySelector('#detail-light').value)).cells;
  });
  assert.ok(route.length > 0);
  assert.deepEqual(route.filter((c) => ROOMS_WALLS.includes(c)), []);
  await shot(page, 'rooms-walls');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('wall mode toggles a wall live and the link carries it; a wall on the start is refused naming world.walls', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 500);
  const grid = page.locator('#config-grids canvas[data-configuration="0"]');
  await grid.scrollIntoViewIfNeeded();
  await page.check('#wall-mode');
  let [x, y] = await cellPoint(grid, 7, 5, 3);
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.playground.experiment.config.world.walls?.includes(7));
  assert.deepEqual((await linked(page)).world.walls, [7], 'the link holds the wall');
  assert.equal(await steps(page), 500, 'a wall applies live');
  await page.waitForFunction(() => document.querySelector('#world-canvas').dataset.walls === '7');
  assert.deepEqual(await cellColour(page, '#world-canvas', 7), await wallColour(page));
  // Again: the wall goes.
  [x, y] = await cellPoint(grid, 7, 5, 3);
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.playground.experiment.config.world.walls?.length === 0);
  assert.deepEqual((await linked(page)).world.walls, []);
  // The start cell (the world's own, read from the configuration) cannot be a wall.
  const startCell = (await linked(page)).world.start;
  [x, y] = await cellPoint(grid, startCell, 5, 3);
  await page.mouse.click(x, y);
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), new RegExp(`^world\\.walls\\[0\\]: cell ${startCell} is the start cell`));
  assert.deepEqual((await linked(page)).world.walls, [], 'the refused wall is not in force');
  assert.equal(await page.locator('#config-grids canvas[data-configuration="0"]').getAttribute('data-walls'), '', 'the editor shows the walls in force');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a wall added to a version-1 experiment makes it version 2; a click on a wall does not move the animat', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const hash = await versionOneLinkFor(p0, 'eq16');
  await closePage(p0);

  const { page, errors } = await open(env.browser, env.base + hash);
  assert.equal((await linked(page)).version, 1);
  assert.match(await text(page, '#learner-setting-now'), /configuration version 1/);
  await page.check('#wall-mode');
  const grid = page.locator('#config-grids canvas[data-configuration="1"]');
  await grid.scrollIntoViewIfNeeded();
  const [x, y] = await cellPoint(grid, 2, 5, 3);
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.playground.experiment.config.version === 2);
  const c = await linked(page);
  assert.equal(c.version, 2, 'the link is version 2');
  assert.deepEqual(c.world.walls, [2]);
  assert.equal(c.learner.initial_q, 'zero', 'the learner is still the paper\'s, written out');
  assert.equal(c.learner.crystallise, null);
  await page.waitForFunction(() => /configuration version 2/.test(document.querySelector('#learner-setting-now').value));
  assert.equal(await page.locator('#message').isVisible(), false, 'no error');

  // Click-to-place: a wall is refused by the engine, naming the position; a free cell is taken.
  const canvas = page.locator('#world-canvas');
  await canvas.scrollIntoViewIfNeeded();
  const before = await page.evaluate(() => window.playground.experiment.worldView().position);
  let [px, py] = await cellPoint(canvas, 2, 5, 3);
  await page.mouse.click(px, py);
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), /^position: cell 2 is a wall/);
  assert.equal(await page.evaluate(() => window.playground.experiment.worldView().position), before);
  const free = await page.evaluate(() => window.playground.experiment.freeCells());
  assert.ok(!free.includes(2) && free.length === 14);
  const target = free.find((cell) => cell !== before);
  [px, py] = await cellPoint(canvas, target, 5, 3);
  await page.mouse.click(px, py);
  await page.waitForFunction((t) => window.playground.experiment.worldView().position === t, target);
  assert.deepEqual(errors, []);
  await closePage(page);
});
