// The editors: a rule edit and a panel move apply live without resetting
// what was learned; a grid size change starts a new run; a bad value names
// its field; learner changes apply live.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, steps, shot, text, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const config = (page) => page.evaluate(() => JSON.parse(window.playground.experiment.handle.configJson()));
const floors = (page) => page.evaluate(() => window.playground.experiment.handle.worldView().floors);

test('editing a rule applies live and keeps the step count', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 5000);
  const hash = page.url();
  const reward = page.getByLabel('rule 1 reward');
  await reward.fill('3');
  await reward.press('Enter');
  await reward.dispatchEvent('change');
  await page.waitForFunction(() => JSON.parse(window.playground.experiment.handle.configJson()).phases[0].rules.rules[0].reward === 3);
  assert.equal(await steps(page), 5000, 'the learner was not reset');
  assert.notEqual(page.url(), hash, 'the link follows the edit');
  await page.click('#add-rule');
  assert.equal((await config(page)).phases[0].rules.rules.length, 3);
  await page.getByLabel('rule 3 light').selectOption('none');
  await page.locator('#rules-table tbody tr').nth(2).getByTitle('Move up (the first matching rule wins).').click();
  let rules = (await config(page)).phases[0].rules.rules;
  assert.equal(rules[1].light, 'none');
  await page.locator('#rules-table tbody tr').nth(1).getByTitle('Remove this rule.').click();
  rules = (await config(page)).phases[0].rules.rules;
  assert.deepEqual(rules.map((r) => r.light), ['blue', 'green']);
  // The §3.3 experiment by hand: eq17's rules, then eq18's, on the same learner.
  await page.selectOption('#rules-preset', 'eq18');
  await page.click('#rules-preset-apply');
  rules = (await config(page)).phases[0].rules.rules;
  assert.deepEqual(rules.map((r) => r.reward), [4, 4]);
  assert.equal(await steps(page), 5000);
  // A bad value is refused with its field named, and the table shows the rules in force.
  const pos = page.getByLabel('rule 1 position');
  await pos.fill('99');
  await pos.dispatchEvent('change');
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), /^rules\.rules\[0\]\.position/);
  assert.equal(await pos.inputValue(), '');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('panels move by click and drag, also between configurations', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 2000);
  const grids = page.locator('#config-grids canvas');
  await page.locator('#config-grids').scrollIntoViewIfNeeded();
  const cell = async (i, c) => {
    const box = await grids.nth(i).boundingBox();
    const col = c % 5;
    const row = Math.floor(c / 5);
    return [box.x + ((col + 0.5) * box.width) / 5, box.y + ((2 - row + 0.5) * box.height) / 3];
  };
  // Drag World1's blue panel from 14 to 4.
  let [x, y] = await cell(0, 14);
  await page.mouse.move(x, y);
  await page.mouse.down();
  [x, y] = await cell(0, 4);
  await page.mouse.move(x, y, { steps: 4 });
  await page.mouse.up();
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().floors[0][4] === 'blue');
  let f = await floors(page);
  assert.equal(f[0][14], 'white');
  // Move it on to World2's cell 7.
  [x, y] = await cell(0, 4);
  await page.mouse.move(x, y);
  await page.mouse.down();
  [x, y] = await cell(1, 7);
  await page.mouse.move(x, y, { steps: 6 });
  await page.mouse.up();
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().floors[1][7] === 'blue');
  f = await floors(page);
  assert.equal(f[0][4], 'white');
  // A click cycles white → blue → green.
  [x, y] = await cell(0, 2);
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().floors[0][2] === 'blue');
  await page.mouse.click(x, y);
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().floors[0][2] === 'green');
  assert.equal(await steps(page), 2000, 'panel edits keep the learner');
  const w = (await config(page)).world;
  assert.deepEqual(w.configurations[1].panels.find((p) => p.cell === 7), { cell: 7, colour: 'blue' });
  await page.fill('#lights', 'green, blue, none');
  await page.locator('#lights').dispatchEvent('change');
  await page.selectOption('#after-completion', 'stay');
  await page.selectOption('#switching', 'alternate');
  const w2 = (await config(page)).world;
  assert.deepEqual([w2.lights, w2.after_completion, w2.switching], [['green', 'blue', 'none'], 'stay', 'alternate']);
  await shot(page, 'world-editor');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a new grid size starts a new run; learner edits apply live', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 1000);
  await page.fill('#grid-width', '4');
  assert.ok(await page.locator('#grid-note.invalid').isVisible(), 'the page says a new run is needed');
  await page.click('#grid-apply');
  await page.waitForFunction(() => window.playground.experiment.handle.worldView().width === 4);
  assert.equal(await steps(page), 0);
  const c = await config(page);
  assert.equal(c.world.start, 10, 'start 10 still fits a 4 × 3 grid');
  await runSteps(page, 500);
  await page.fill('#learner-kappa', '0.05');
  await page.locator('#learner-kappa').dispatchEvent('change');
  assert.equal((await config(page)).learner.kappa, 0.05);
  assert.equal(await steps(page), 500);
  await page.fill('#learner-eta_q', '7');
  await page.locator('#learner-eta_q').dispatchEvent('change');
  assert.match(await text(page, '#message-text'), /^learner\.eta_q: must be a number in \[0, 1\], got 7/);
  assert.equal(await page.locator('#learner-eta_q').inputValue(), '0.2');
  await page.selectOption('#learner-kind', 'flat');
  await page.waitForFunction(() => !window.playground.experiment.handle.isNested());
  assert.match(await text(page, '#about-what'), /flat/);
  assert.deepEqual(errors, []);
  await closePage(page);
});
