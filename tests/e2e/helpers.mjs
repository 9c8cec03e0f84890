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
