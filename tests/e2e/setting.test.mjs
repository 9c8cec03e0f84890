// The learner's setting (issue 9 item 1, issue 10, issue 26): the panel says
// which setting runs — paper-literal (the paper's algorithm), recommended
// (for larger worlds: a version-2 experiment's defaults) or custom — and
// switching it, initial_q, the position skills' start or crystallisation (its
// settling of η_Q and of w_B included) edits the learner live, the share link
// following; a version-1 link switched to recommended becomes version 2,
// without an error; a grid larger than the paper's warns under paper-literal;
// γ "by the world's width" shows the value it takes; and the crystallised
// skills the engine reports after training rooms are the ones the panel lists
// (and the structure graph marks).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, runSteps, steps, text, shot, versionOneLinkFor, ARTIFACTS, linked, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

const settings = (page) => page.evaluate(() => window.playground.experiment.learnerSettings());
const running = (page) => page.locator('#learner-setting').evaluate((s) => s.dataset.running);

async function loadPreset(page, name) {
  await page.selectOption('#preset', name);
  await page.click('#load-preset');
  await page.waitForFunction((n) => document.querySelector('#about-what').textContent.startsWith(n), name);
}

/**
 * Chooses the named setting, waits until it runs, and checks that the
 * experiment is now configuration `version`, with no version error, and that
 * the panel says so. Returns the linked configuration.
 */
async function switchTo(page, name, version) {
  await page.selectOption('#learner-setting', name);
  await page.waitForFunction((n) => window.playground.experiment.setting() === n, name);
  const c = await linked(page);
  assert.equal(c.version, version, name);
  assert.equal(await page.locator('#message').isVisible(), false, 'no version error');
  assert.match(await text(page, '#learner-setting-now'), new RegExp(`^Running: ${name}\\..*configuration version ${version}\\)`));
  return c;
}

/** Types `value` into the input `sel` and commits it. */
async function enter(page, sel, value) {
  await page.fill(sel, String(value));
  await page.locator(sel).dispatchEvent('change');
}

test('the setting selector switches paper-literal ↔ recommended live and the link follows', async () => {
  const { page, errors } = await open(env.browser, env.base);
  const all = await settings(page);
  const [, recommended] = all;
  assert.deepEqual(all.map((s) => s.name), ['paper-literal', 'recommended']);
  assert.deepEqual(all.map((s) => s.share), ['off', 'spatial']);
  assert.deepEqual(all.map((s) => s.share_across_completion), [true, 'terminal']);
  assert.deepEqual(all.map((s) => s.eta_q_crystallised), [1, 0.1]);
  assert.deepEqual(all.map((s) => s.initial_q_position_moves), [null, 'zero']);
  assert.deepEqual(all.map((s) => s.bottom_up_weight_crystallised), [1, 0.25]);
  assert.deepEqual(all.map((s) => s.position_choices), ['all', 'all']);
  assert.deepEqual(all.map((s) => s.gamma), [0.9, 'diameter']);
  assert.deepEqual([recommended.crystallise.window, recommended.crystallise.fade], [800, 0.85]);
  assert.equal(await page.locator('#learner-setting option').count(), 3, 'the two settings and custom');
  assert.equal(await page.locator('#learner-setting').inputValue(), 'paper-literal');
  assert.match(await page.locator('#learner-setting option[value="paper-literal"]').textContent(), /paper-literal \(the paper's algorithm\)/);
  assert.match(await page.locator('#learner-setting option[value="recommended"]').textContent(), /recommended \(for larger worlds\)/);
  assert.match(await text(page, '#learner-setting-now'), /^Running: paper-literal\. Every Q starts at 0, .*configuration version 2\)\.$/);
  assert.equal(await page.locator('#learner-scale-hint').isVisible(), false, 'the paper\'s own grid: no hint');
  await runSteps(page, 2000);

  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'recommended');
  let l = (await linked(page)).learner;
  assert.equal(l.initial_q, recommended.initial_q);
  assert.deepEqual(l.crystallise, recommended.crystallise);
  assert.deepEqual([l.share, l.share_across_completion], ['spatial', 'terminal']);
  assert.equal(await page.locator('#learner-share').inputValue(), 'spatial');
  assert.equal(await page.locator('#learner-share-across-completion').inputValue(), 'terminal');
  assert.equal(await running(page), 'recommended');
  assert.ok((await text(page, '#learner-setting-now')).startsWith(`Running: recommended. ${recommended.about} (configuration version 2)`), 'the engine\'s line on it');
  assert.equal(await page.locator('#learner-initial_q').inputValue(), 'diameter');
  assert.equal(l.gamma, 'diameter');
  assert.equal(await text(page, '#learner-gamma-now'), '= 0.900 here', 'the paper\'s world is 6 moves across');
  assert.equal(await page.locator('#learner-initial_q_position_moves').inputValue(), 'zero');
  assert.equal(l.initial_q_position_moves, 'zero');
  assert.equal(await page.locator('#learner-crystallise').isChecked(), true);
  assert.equal(await page.locator('#learner-eta_q_crystallised').inputValue(), '0.1');
  assert.equal(l.eta_q_crystallised, 0.1);
  assert.equal(await page.locator('#learner-bottom_up_weight_crystallised').inputValue(), '0.25');
  assert.equal(l.bottom_up_weight_crystallised, 0.25);
  const q = await page.evaluate(() => window.playground.experiment.initialQ());
  assert.ok(q < 0, `diameter starts below 0, got ${q}`);
  assert.match(await text(page, '#learner-initial_q-start'), new RegExp(`every Q starts at ${q.toFixed(2).replace('-', '−')}, the position skills' moves at 0\\.00\\.`));
  assert.equal(await steps(page), 2000, 'live: the learner is kept');

  // The position skills' start: "as initial Q" is null (the paper's), a
  // number is live and shown, a bad one refused naming the field.
  await page.selectOption('#learner-initial_q_position_moves', 'same');
  await page.waitForFunction(() => window.playground.experiment.config.learner.initial_q_position_moves === null);
  assert.equal((await linked(page)).learner.initial_q_position_moves, null);
  assert.equal(await running(page), 'custom', 'the paper\'s start with the recommended rest: no named setting');
  assert.match(await text(page, '#learner-initial_q-start'), new RegExp(`every Q starts at ${q.toFixed(2).replace('-', '−')}\\.$`));
  await page.selectOption('#learner-initial_q_position_moves', 'number');
  await page.waitForFunction(() => typeof window.playground.experiment.config.learner.initial_q_position_moves === 'number');
  await enter(page, '#learner-initial_q_position_moves-value', -2);
  await page.waitForFunction(() => window.playground.experiment.config.learner.initial_q_position_moves === -2);
  assert.match(await text(page, '#learner-initial_q-start'), /the position skills' moves at −2\.00\./);
  assert.equal(await running(page), 'custom');
  await enter(page, '#learner-initial_q_position_moves-value', 5e6);
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), /^learner\.initial_q_position_moves: /);
  assert.equal(await page.locator('#learner-initial_q_position_moves-value').inputValue(), '-2', 'the value in force is shown again');
  // Leave the field as a user would (Playwright's selectOption would blur it
  // after the select's change, re-committing the value shown).
  await page.locator('#learner-initial_q_position_moves-value').blur();
  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'recommended');

  // What the position skills choose among: live, and the link follows.
  assert.equal(await page.locator('#learner-position_choices').inputValue(), 'all');
  await page.selectOption('#learner-position_choices', 'moves');
  await page.waitForFunction(() => window.playground.experiment.config.learner.position_choices === 'moves');
  assert.equal(await running(page), 'custom');
  assert.equal((await linked(page)).learner.position_choices, 'moves');
  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'recommended');

  // w_B of a crystallised skill: 1 (the paper's) is live and off every
  // named setting; a value out of [0, 1] is refused naming the field.
  await enter(page, '#learner-bottom_up_weight_crystallised', 1);
  await page.waitForFunction(() => window.playground.experiment.config.learner.bottom_up_weight_crystallised === 1);
  assert.equal(await running(page), 'custom');
  assert.equal((await linked(page)).learner.bottom_up_weight_crystallised, 1);
  await enter(page, '#learner-bottom_up_weight_crystallised', -0.5);
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), /^learner\.bottom_up_weight_crystallised: .*\[0, 1\]/);
  assert.equal(await page.locator('#learner-bottom_up_weight_crystallised').inputValue(), '1', 'the value in force is shown again');
  await page.locator('#learner-bottom_up_weight_crystallised').blur();
  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'recommended');

  // The settling factor: a value out of [0, 1] is refused naming the field,
  // one inside is live and off every named setting.
  await enter(page, '#learner-eta_q_crystallised', 1.5);
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), /^learner\.eta_q_crystallised: .*\[0, 1\]/);
  assert.equal(await page.locator('#learner-eta_q_crystallised').inputValue(), '0.1', 'the value in force is shown again');
  await enter(page, '#learner-eta_q_crystallised', 0.5);
  await page.waitForFunction(() => window.playground.experiment.config.learner.eta_q_crystallised === 0.5);
  assert.equal((await linked(page)).learner.eta_q_crystallised, 0.5);
  assert.equal(await running(page), 'custom');
  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'recommended');
  // One crystallisation field off the rule: custom.
  await enter(page, '#learner-crystallise-window', 50);
  await page.waitForFunction(() => window.playground.experiment.setting() === undefined);
  assert.equal((await linked(page)).learner.crystallise.window, 50);
  assert.equal(await running(page), 'custom');
  assert.equal(await page.locator('#learner-setting').inputValue(), 'custom');
  assert.match(await text(page, '#learner-setting-now'), /^Running: custom\./);

  await page.selectOption('#learner-setting', 'paper-literal');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'paper-literal');
  l = (await linked(page)).learner;
  assert.deepEqual([l.initial_q, l.crystallise, l.eta_q_crystallised, l.initial_q_position_moves], ['zero', null, 1, null]);
  assert.equal(await page.locator('#learner-initial_q_position_moves').inputValue(), 'same');
  assert.equal(await page.locator('#learner-crystallise-window').isDisabled(), true);
  assert.equal(await page.locator('#learner-eta_q_crystallised').isDisabled(), true);
  assert.equal(await page.locator('#learner-bottom_up_weight_crystallised').isDisabled(), true);

  // initial_q as a number; a bad one is refused naming the field.
  await page.selectOption('#learner-initial_q', 'number');
  await page.waitForFunction(() => typeof window.playground.experiment.config.learner.initial_q === 'number');
  await enter(page, '#learner-initial_q-value', -7);
  await page.waitForFunction(() => window.playground.experiment.config.learner.initial_q === -7);
  assert.equal((await linked(page)).learner.initial_q, -7);
  assert.equal(await running(page), 'custom');
  assert.match(await text(page, '#learner-initial_q-start'), /every Q starts at −7\.00\./);
  await enter(page, '#learner-initial_q-value', -5e6);
  await page.waitForSelector('#message.error');
  assert.match(await text(page, '#message-text'), /^learner\.initial_q: /);
  assert.equal(await page.locator('#learner-initial_q-value').inputValue(), '-7', 'the value in force is shown again');
  // Crystallisation on takes the recommended rule.
  await page.check('#learner-crystallise');
  await page.waitForFunction(() => window.playground.experiment.config.learner.crystallise !== null);
  assert.deepEqual((await linked(page)).learner.crystallise, recommended.crystallise);
  assert.equal(await steps(page), 2000);
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('a version-1 link switched to recommended becomes version 2 without an error, and back to paper-literal stays version 2', async () => {
  const { page: p0 } = await open(env.browser, env.base);
  const hash = await versionOneLinkFor(p0, 'routes');
  await closePage(p0);

  const { page, errors } = await open(env.browser, env.base + hash);
  assert.equal((await linked(page)).version, 1);
  assert.equal(await running(page), 'paper-literal', 'a version-1 experiment runs the paper\'s algorithm');
  assert.match(await text(page, '#learner-setting-now'), /configuration version 1\)/);
  await runSteps(page, 1000);
  const c = await switchTo(page, 'recommended', 2);
  const recommended = (await settings(page)).find((s) => s.name === 'recommended');
  assert.equal(c.learner.initial_q, 'diameter');
  assert.deepEqual(c.learner.crystallise, recommended.crystallise);
  assert.deepEqual([c.learner.share, c.learner.share_across_completion, c.learner.eta_q_crystallised, c.learner.initial_q_position_moves, c.learner.bottom_up_weight_crystallised], ['spatial', 'terminal', 0.1, 'zero', 0.25]);
  // Back to the paper's fields: a version-2 experiment stays version 2.
  assert.equal((await switchTo(page, 'paper-literal', 2)).learner.share, 'off');
  assert.equal(await steps(page), 1000);
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('on a grid larger than the paper\'s, paper-literal says it needs many millions of steps', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await loadPreset(page, 'rooms');
  assert.equal(await running(page), 'recommended');
  assert.equal(await page.locator('#learner-scale-hint').isVisible(), false);
  await page.selectOption('#learner-setting', 'paper-literal');
  await page.waitForFunction(() => window.playground.experiment.setting() === 'paper-literal');
  assert.ok(await page.locator('#learner-scale-hint').isVisible());
  assert.match(await text(page, '#learner-scale-hint'), /^This 8 × 8 grid is larger than the paper's world \(64 cells against \d+\): here the paper-literal learner needs many millions of steps/);
  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => document.querySelector('#learner-scale-hint').hidden);
  assert.deepEqual(errors, []);
  await closePage(page);
});

test('γ "by the world\'s width" shows its value in this world; a number chosen starts there; paper-literal sets 0.9', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await loadPreset(page, 'four-rooms');
  assert.equal(await running(page), 'recommended');
  assert.equal(await page.locator('#learner-gamma').inputValue(), 'diameter');
  assert.equal(await page.locator('#learner-gamma-value').isVisible(), false);
  // four-rooms is 20 moves across: 1 − 1.5/20.
  assert.equal(await page.evaluate(() => window.playground.experiment.gamma()), 0.925);
  assert.equal(await text(page, '#learner-gamma-now'), '= 0.925 here');
  await page.selectOption('#learner-gamma', 'number');
  await page.waitForFunction(() => window.playground.experiment.config.learner.gamma === 0.925);
  assert.equal((await linked(page)).learner.gamma, 0.925, 'the link follows');
  assert.equal(await page.locator('#learner-gamma-value').inputValue(), '0.925');
  assert.equal(await text(page, '#learner-gamma-now'), '');
  assert.equal(await running(page), 'custom', 'a number is not the recommended setting');
  await page.selectOption('#learner-setting', 'paper-literal');
  await page.waitForFunction(() => window.playground.experiment.config.learner.gamma === 0.9);
  await page.selectOption('#learner-setting', 'recommended');
  await page.waitForFunction(() => window.playground.experiment.config.learner.gamma === 'diameter');
  assert.equal(await text(page, '#learner-gamma-now'), '= 0.925 here');
  assert.deepEqual(errors, []);
  await closePage(page);
});

/** The crystallised skills the engine reports, and those the panel lists and the structure graph marks. */
const crystalState = (page) => page.evaluate(() => {
  const c = window.playground.experiment.crystal();
  const ids = (sel) => [...document.querySelectorAll(sel)].map((e) => Number(e.dataset.choice));
  return {
    engine: c.skills.filter((s) => s.crystallised).map((s) => s.choice),
    log: c.log,
    listed: ids('#crystal-now li'),
    logged: [...document.querySelectorAll('#crystal-log li')].map((e) => ({ choice: Number(e.dataset.choice), step: Number(e.dataset.step), kind: e.dataset.kind, text: e.textContent })),
    marked: ids('#structure [data-crystallised]'),
    drawn: ids('#structure [data-choice]'),
    summary: document.querySelector('#crystal-summary').textContent,
  };
});

test('the crystallised skills and the log after training rooms are the engine\'s', async () => {
  const { page, errors } = await open(env.browser, env.base);
  await loadPreset(page, 'rooms');
  // The preset's rule (the recommended one: windows of 800 returns, fading by 0.85)
  // crystallises few skills, if any, in 100 k steps: they show the engine's
  // state, whatever it is.
  await runSteps(page, 100_000);
  await page.waitForFunction(() => document.querySelector('#crystal-summary').textContent.startsWith(`${window.playground.experiment.crystal().skills.filter((s) => s.crystallised).length} of 70 skills crystallised`));
  let s = await crystalState(page);
  assert.deepEqual(s.listed, s.engine);
  assert.equal(s.logged.length, s.log.length);
  // A shorter window and a quicker fade (seeds 1–8 natively: 30–37 skills
  // crystallised 150 k steps later); the edit is live.
  await enter(page, '#learner-crystallise-window', 20);
  await enter(page, '#learner-crystallise-fade', 0.3);
  await page.waitForFunction(() => window.playground.experiment.config.learner.crystallise.fade === 0.3);
  assert.equal(await running(page), 'custom');
  await runSteps(page, 150_000);
  await page.waitForFunction(() => {
    const c = window.playground.experiment.crystal();
    return document.querySelectorAll('#crystal-log li').length === c.log.length
      && document.querySelector('#crystal-summary').textContent.startsWith(`${c.skills.filter((k) => k.crystallised).length} of`);
  });
  s = await crystalState(page);
  assert.ok(s.engine.length > 0, 'skills crystallised');
  assert.deepEqual(s.listed, s.engine, 'the panel lists what the engine reports');
  assert.match(s.summary, new RegExp(`^${s.engine.length} of 70 skills crystallised now`));
  const newest = [...s.log].reverse();
  assert.deepEqual(s.logged.map(({ choice, step, kind }) => ({ choice, step, kind })), newest.map(({ choice, step, kind }) => ({ choice, step, kind })), 'the log, newest first');
  const first = s.logged[0];
  assert.match(first.text, new RegExp(`^step [\\d\\u2009]+: Q${first.choice} (crystallised|re-opened)$`));
  assert.equal(Number(first.text.match(/^step ([\d\u2009]+)/)[1].replace(/\D/g, '')), first.step);
  // The structure graph marks exactly the crystallised skills it draws.
  await page.waitForFunction(() => document.querySelector('#structure [data-choice]'));
  s = await crystalState(page);
  assert.deepEqual(s.marked, s.drawn.filter((u) => s.engine.includes(u)));
  await page.locator('#learner-panel').screenshot({ path: `${ARTIFACTS}learner-crystallised.png` });
  await shot(page, 'rooms-crystallised');
  assert.deepEqual(errors, []);
  await closePage(page);
});
