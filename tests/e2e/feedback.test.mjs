// The page answers where the user is and loses nothing it did not say it
// would: an error stays in view however far down the edit was made and goes
// once a later action succeeds (a good link after a bad one too); a preset
// picked but not loaded survives play and pause; an empty or refused seed
// keeps the run; a cell outside the grid in the skill detail or bottom-up
// view is refused by name, not thrown; a smaller grid moves its panels in and
// says so; the recent path never joins cells that are not neighbours; "compare
// with flat" is in the link; on a touch screen a focused field shows its title
// (what it is, its range), which no hover tooltip would.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, steps, text, value, PHONE, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const shownMessage = (page) => page.evaluate(() => {
  const m = document.querySelector('#message');
  if (m.hidden) return null;
  const r = m.getBoundingClientRect();
  return { text: document.querySelector('#message-text').textContent, inView: r.top >= 0 && r.bottom <= window.innerHeight, kind: m.className };
});

/** Types `v` into `sel` and commits it (a change event), as a user's Enter or blur does. */
async function enter(page, sel, v) {
  await page.fill(sel, v);
  await page.locator(sel).dispatchEvent('change');
}

test('an error from an edit far down the page is in view, and the next good edit clears it', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.locator('#learner-gamma-value').scrollIntoViewIfNeeded();
  await enter(page, '#learner-gamma-value', '5');
  const m = await shownMessage(page);
  assert.ok(m, 'an error is shown');
  assert.match(m.text, /learner\.gamma: must be a number in \[0, 1\) or "diameter", got 5/);
  assert.ok(m.inView, 'the message is in the window where the field is, not scrolled away at the top');
  assert.equal(await value(page, '#learner-gamma-value'), '0.9', 'the field shows the value in force again');
  await enter(page, '#learner-kappa', '0.05');
  assert.equal(await shownMessage(page), null, 'a later edit that succeeds clears the error');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a good link opened after a bad one clears the bad link\'s message', async () => {
  const { page, errors } = await open(env.browser, `${env.base}#v1.garbage`);
  assert.match((await shownMessage(page)).text, /This link could not be opened/);
  const good = await page.evaluate(async () => {
    const m = await import('/pkg/nestedq.js');
    return '#' + m.encodeLink(JSON.stringify({ ...JSON.parse(m.presetJson('eq16')), seed: 7 }));
  });
  await page.evaluate((h) => { location.hash = h; }, good);
  await page.waitForFunction(() => window.playground.experiment.config.seed === 7);
  assert.equal(await shownMessage(page), null);
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a preset picked but not yet loaded stays picked through play and pause', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.selectOption('#preset', 'rooms');
  await page.click('#play');
  await page.waitForFunction(() => window.playground.experiment.handle.steps() > 0);
  await page.click('#play');
  assert.equal(await value(page, '#preset'), 'rooms', 'play and pause leave the menu alone');
  await page.click('#load-preset');
  await page.waitForFunction(() => window.playground.experiment.config.preset === 'rooms');
  assert.equal(await value(page, '#preset'), 'rooms');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('an empty or refused seed keeps the run and shows its seed again', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 2000);
  for (const bad of ['', '-1', '1.5']) {
    await enter(page, '#seed', bad);
    assert.match((await shownMessage(page)).text, /^seed: must be an integer in \[0, \d+\], got /, `seed "${bad}"`);
    assert.equal(await value(page, '#seed'), '1', 'the field shows the run\'s seed');
    assert.equal(await steps(page), 2000, 'the run is kept');
  }
  assert.match((await shownMessage(page)).text, /got 1\.5$/);
  await enter(page, '#seed', '4');
  await page.waitForFunction(() => window.playground.experiment.config.seed === 4);
  assert.equal(await shownMessage(page), null);
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a cell outside the grid in the skill detail or the bottom-up view is refused by name', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await runSteps(page, 2000);
  const summary = await text(page, '#trace-summary');
  for (const bad of ['99', '-1']) {
    await enter(page, '#detail-start', bad);
    assert.equal((await shownMessage(page)).text, `Skill detail, from cell: must be an integer in [0, 14], got ${bad}`);
    assert.equal(await value(page, '#detail-start'), '10', 'the last traced cell stays');
    assert.equal(await text(page, '#trace-summary'), summary, 'and the trace shown is that cell\'s');
  }
  await enter(page, '#detail-start', '3');
  await page.waitForFunction(() => document.querySelector('#trace-summary').textContent.includes('start 3'));
  assert.equal(await shownMessage(page), null);
  await enter(page, '#bu-cell', '-1');
  assert.match((await shownMessage(page)).text, /^Bottom-up, cell: must be an integer in \[0, 14\], got -1/);
  assert.notEqual(await value(page, '#bu-cell'), '-1');
  assert.deepEqual(errors, [], 'nothing is thrown past the page');
  await closePage(page);
});

test('a smaller grid moves the panels outside it to free cells inside and says so', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await page.fill('#grid-width', '1');
  await page.fill('#grid-height', '6');
  await page.click('#grid-apply');
  await page.waitForFunction(() => window.playground.experiment.config.world.width === 1);
  const w = await page.evaluate(() => window.playground.experiment.config.world);
  // 5 × 3 → 1 × 6: the panels at 14 (row 2, column 4) go to row 2, column 0 = cell 2.
  assert.deepEqual(w.configurations.map((c) => c.panels.map((p) => [p.cell, p.colour]).sort()), [[[0, 'green'], [2, 'blue']], [[0, 'blue'], [2, 'green']]]);
  assert.equal(w.start, 5, 'the start (10) moved to the last cell');
  const note = await text(page, '#grid-note');
  assert.match(note, /World1's blue panel moved from cell 14 to 2/);
  assert.match(note, /World2's green panel moved from cell 14 to 2/);
  assert.match(note, /the start moved from cell 10 to 5/);
  // Every configuration keeps a panel of each colour, so every light can be completed:
  // the optimum is above −1 a step (with a panel dropped the run gets stuck at −1.000).
  await page.waitForFunction(() => /\d/.test(document.querySelector('#stat-optimum').textContent));
  const optimum = Number((await text(page, '#stat-optimum')).replace('−', '-'));
  assert.ok(optimum > -1, `optimum ${optimum}`);
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('the recent path joins only neighbouring cells (no line through walls for the jump to the start)', async () => {
  const { page, errors } = await open(env.browser, env.base);
  const segments = await page.evaluate(async () => {
    const { drawPath } = await import('/js/grid.js');
    const count = (cells) => {
      let n = 0;
      const ctx = { beginPath() {}, moveTo() {}, lineTo() { n += 1; }, stroke() {} };
      drawPath(ctx, cells, { width: 8, height: 8, size: 10 });
      return n;
    };
    // rooms: a walk 14 → 15, the completion's jump 15 → 56 (across the wall), a step 56 → 57.
    return { walk: count([14, 15, 56, 57]), rowEnd: count([7, 8]), still: count([3, 3]) };
  });
  assert.deepEqual(segments, { walk: 2, rowEnd: 0, still: 0 }, 'cells 7 and 8 are at the two ends of a row, not neighbours');
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('"compare with flat" travels in the link beside the experiment, outside the engine\'s part', async () => {
  const { page, errors, close } = await open(env.browser, env.base);
  await page.check('#compare-flat');
  await page.waitForFunction(() => location.hash.includes('&flat=1'));
  const url = page.url();
  const engineLink = url.slice(url.indexOf('#') + 1).split('&')[0];
  assert.equal(engineLink, await page.evaluate(() => window.playground.experiment.link()), 'the engine\'s link is unchanged');
  const other = await open(env.browser, url);
  assert.equal(await other.page.evaluate(() => window.playground.experiment.compareFlat), true);
  assert.match(await text(other.page, '#about-what'), /nested \+ flat/);
  await page.uncheck('#compare-flat');
  await page.waitForFunction(() => !location.hash.includes('&flat=1'));
  assert.deepEqual([...errors, ...other.errors], []);
  await other.close();
  await close();
});

test('on a touch screen a field tapped shows its title, its range with it, until it loses the focus', async () => {
  const { page, errors } = await open(env.browser, env.base, { device: PHONE });
  const gamma = page.locator('#learner-gamma-value');
  await gamma.scrollIntoViewIfNeeded();
  await gamma.tap();
  await page.waitForFunction(() => !document.querySelector('#tap-tip').hidden);
  assert.equal(await text(page, '#tap-tip'), await gamma.getAttribute('title'));
  assert.match(await text(page, '#tap-tip'), /Range \[0, 1\)/);
  const [tip, field] = [await page.locator('#tap-tip').boundingBox(), await gamma.boundingBox()];
  assert.ok(tip.y + tip.height <= field.y || tip.y >= field.y + field.height, 'the tip does not cover the field');
  await page.locator('#h-learner').tap();
  await page.waitForFunction(() => document.querySelector('#tap-tip').hidden);
  assert.deepEqual(errors, []);
  await closePage(page);
});
