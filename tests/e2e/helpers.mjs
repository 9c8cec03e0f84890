// Shared set-up for the end-to-end tests: a server on a free port, Debian's
// headless Chromium, pages that record console errors and page errors, and
// screenshots under target/e2e/.
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from '../../scripts/serve.mjs';

export const ARTIFACTS = fileURLToPath(new URL('../../target/e2e/', import.meta.url));

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run',
];

/** Starts a server and a browser; `close()` stops both. */
export async function start() {
  const server = await serve({ port: 0 });
  const base = `http://127.0.0.1:${server.address().port}/`;
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });
  mkdirSync(ARTIFACTS, { recursive: true });
  return {
    base,
    browser,
    async close() {
      await browser.close();
      await new Promise((ok) => server.close(ok));
    },
  };
}

/** A fresh page (own context) at `url`, ready once the engine has loaded. */
export async function open(browser, url, { permissions = [] } = {}) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 }, acceptDownloads: true });
  if (permissions.length) await context.grantPermissions(permissions, { origin: new URL(url).origin });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]');
  return { page, errors, context };
}

export const text = (page, sel) => page.locator(sel).textContent();
export const value = (page, sel) => page.locator(sel).inputValue();

/** The page's step count as a number. */
export async function steps(page) {
  return Number((await page.locator('#stat-steps').evaluate((e) => e.value)).replace(/\D/g, ''));
}

/** Runs exactly `n` steps through the page's "Run" control and waits for them. */
export async function runSteps(page, n) {
  const before = await page.evaluate(() => window.playground.experiment.handle.steps());
  await page.fill('#run-n', String(n));
  await page.click('#run-n-button');
  await page.waitForFunction((t) => window.playground.experiment.handle.steps() === t && !window.playground.runner.busy, before + n);
  await page.waitForFunction(() => !document.querySelector('#about-checksum').textContent.startsWith('('));
}

/** Step count, reward sum and checksum as the "about this run" line shows them. */
export async function about(page) {
  return {
    steps: await text(page, '#about-steps'),
    sum: await text(page, '#about-sum'),
    checksum: await text(page, '#about-checksum'),
  };
}

export async function shot(page, name) {
  await page.screenshot({ path: `${ARTIFACTS}${name}.png`, fullPage: true });
}

/** A preset's configuration as the engine writes it (a JS object), read in `page`. */
export async function presetConfig(page, name) {
  return JSON.parse(await page.evaluate(async (n) => {
    const m = await import('/pkg/nestedq.js');
    await m.default();
    return m.presetJson(n);
  }, name));
}

/** The share-link hash ('#v1.…') the page's own engine makes for `config`. */
export async function linkFor(page, config) {
  return page.evaluate(async (json) => {
    const m = await import('/pkg/nestedq.js');
    await m.default();
    return '#' + m.encodeLink(json);
  }, JSON.stringify(config));
}

/**
 * The paper's eq16 experiment on a `width` × `height` grid: start cell and
 * panels moved into it (the panels in the first and last cell, swapped
 * between the two configurations; one cell: one panel each).
 */
export function worldOf(eq16, width, height, seed = 5) {
  const c = structuredClone(eq16);
  const last = width * height - 1;
  c.seed = seed;
  c.world.width = width;
  c.world.height = height;
  c.world.start = Math.min(c.world.start, last);
  const [a, b] = c.world.configurations;
  a.panels = last === 0 ? [{ cell: 0, colour: 'green' }] : [{ cell: 0, colour: 'green' }, { cell: last, colour: 'blue' }];
  b.panels = last === 0 ? [{ cell: 0, colour: 'blue' }] : [{ cell: 0, colour: 'blue' }, { cell: last, colour: 'green' }];
  return c;
}
