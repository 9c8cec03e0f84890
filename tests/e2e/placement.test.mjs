// Changes the experiment makes on the views' behalf and announces itself:
// a click on the world puts the animat there (and the bottom-up view, which
// follows the current state, shows it at once, also while paused),
// "make current" switches the configuration, "reset world" puts the animat
// back keeping what was learned, the grid button at the same size restarts.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, steps, text, value, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const worldView = (page) => page.evaluate(() => window.playground.experiment.handle.worldView());

test('placing the animat, switching configuration and resetting the world keep the learner', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 1000);
  // A cell the animat is not in (positions count from the bottom-left, 0–4 the bottom row).
  const target = (await worldView(page)).position === 12 ? 2 : 12;
  const box = await page.locator('#world-canvas').boundingBox();
  const [col, row] = [target % 5, Math.floor(target / 5)];
  await page.mouse.click(box.x + ((col + 0.5) * box.width) / 5, box.y + ((2 - row + 0.5) * box.height) / 3);
  await page.waitForFunction((c) => window.playground.experiment.handle.worldView().position === c, target);
  await page.waitForFunction((c) => document.querySelector('#bu-cell').value === String(c), target);
  assert.equal(await steps(page), 1000, 'placing does not step');
  const before = await worldView(page);
  const other = 1 - before.configuration;
  await page.locator('#config-grids .config-grid').nth(other).getByText('make current').click();
  await page.waitForFunction((c) => window.playground.experiment.handle.worldView().configuration === c, other);
  await page.waitForFunction((c) => document.querySelectorAll('#config-grids .config-grid')[c].classList.contains('current'), other);
  // The line follows on the page's next draw, which a loaded machine delays.
  await page.waitForFunction((t) => document.querySelector('#configuration-text').textContent === t, `configuration: World${other + 1}`).catch(() => {});
  assert.equal(await text(page, '#configuration-text'), `configuration: World${other + 1}`);
  assert.equal((await worldView(page)).position, target, 'the animat stays where it is');
  await page.click('#reset-world');
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().position === 10);
  assert.equal(await steps(page), 1000, 'reset world keeps the step count');
  const link = page.url();
  await page.click('#grid-apply');
  await page.waitForFunction(() => document.querySelector('#stat-steps').value === '0');
  assert.equal(page.url(), link, 'the same size is the same experiment from step 0');
  assert.equal(await value(page, '#grid-width'), '5');
  assert.deepEqual(errors, []);
  await closePage(page);
});
