// A panic in the engine is a message, not "unreachable": the boundary's hook
// keeps the panic's message, the page stops its loop, shows the message and
// offers a reload. The panic is forced through the `test-hooks` export that
// `make wasm` builds and `make site` does not (site.test.mjs checks that).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, shot, text, closePage } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env.close(); });

test('a panic while playing reaches the page as its message, the loop stops and a reload is offered', async () => {
  const { page, errors } = await open(env.browser, env.base);
  const link = page.url();
  await page.click('#play');
  await page.waitForFunction(() => window.playground.experiment.handle.steps() > 500);
  // A bug striking inside the engine, out of the page's sight: the hook is
  // called on the handle directly (not through the experiment), so the page
  // learns of the panic from its own next call, in the loop.
  const trap = await page.evaluate(async () => {
    const m = await import(new URL('pkg/nestedq.js', location.href).href);
    try {
      m.Playground.prototype.forcePanic.call(window.playground.experiment.handle, 'forced by the test');
      return 'no panic';
    } catch (e) {
      return `${e.constructor.name}: ${e.message}`;
    }
  });
  assert.equal(trap, 'RuntimeError: unreachable', 'the panic traps, as any panic does');
  await page.waitForSelector('#panic:not([hidden])');
  assert.match(await text(page, '#panic-message'), /^panicked at src[\\/]wasm\.rs:\d+:\d+:\nforced by the test$/);
  assert.match(await text(page, '#panic'), /The engine stopped with an internal error/);
  assert.ok(await page.locator('#panic-reload').isVisible(), 'a reload button is offered');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'panic-reload');
  const state = await page.evaluate(() => ({
    halted: window.playground.runner.halted,
    playing: window.playground.runner.playing,
    inert: document.querySelector('main').inert,
    panicked: window.playground.experiment.panicked,
  }));
  assert.deepEqual({ ...state, panicked: undefined }, { halted: true, playing: false, inert: true, panicked: undefined });
  assert.match(state.panicked, /forced by the test/);
  const shown = await page.locator('#stat-steps').evaluate((e) => e.value);
  await page.waitForTimeout(300);
  assert.equal(await page.locator('#stat-steps').evaluate((e) => e.value), shown, 'the loop has stopped');
  await page.keyboard.press('ArrowRight'); // a step key after the panic does nothing, and throws nothing
  await shot(page, 'panic');
  // The console has the hook's message and nothing else (no uncaught error).
  assert.equal(errors.length, 1, errors.join('\n'));
  assert.match(errors[0], /^console: nestedq engine panicked at src[\\/]wasm\.rs:\d+:\d+:\nforced by the test$/);

  await Promise.all([page.waitForEvent('load'), page.click('#panic-reload')]);
  await page.waitForSelector('body[data-ready="1"]');
  assert.equal(page.url(), link, 'the reload opens the same experiment');
  assert.equal(await page.locator('#panic').isVisible(), false);
  assert.equal(await page.evaluate(() => window.playground.experiment.handle.steps()), 0, 'from step 0');
  await page.click('#step');
  assert.equal(await page.evaluate(() => window.playground.experiment.handle.steps()), 1, 'and it plays');
  assert.equal(errors.length, 1, 'no error after the reload');
  await closePage(page);
});
