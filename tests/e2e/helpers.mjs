// Shared set-up for the end-to-end tests: a server on a free port (the dev
// server on www/, or a plain static server on site/ under a sub-path),
// Debian's headless Chromium, pages that record console errors and page
// errors, and screenshots under target/e2e/.
//
// Run by scripts/e2e.mjs (`make test-e2e`), every file shares one Chromium
// and one of each server, which the runner starts once and names in
// NESTEDQ_E2E_BROWSER (a Playwright browser server's endpoint),
// NESTEDQ_E2E_BASE (the dev server) and NESTEDQ_E2E_SITE (site/ under its
// sub-path); a file run on its own (`node --test tests/e2e/x.test.mjs`)
// starts its own. Either way each test opens its own pages (open(): the
// plain desktop pages of one file share a context).
import { spawn } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from '../../scripts/serve.mjs';

export const ARTIFACTS = fileURLToPath(new URL('../../target/e2e/', import.meta.url));
const SITE = fileURLToPath(new URL('../../site/', import.meta.url));

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run',
];
const LAUNCH = () => ({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });

/** The shared browser if the runner started one, else a browser of this file's own. */
async function browser() {
  mkdirSync(ARTIFACTS, { recursive: true });
  const shared = process.env.NESTEDQ_E2E_BROWSER;
  // close() on a connected browser closes this file's contexts and disconnects.
  return shared ? chromium.connect(shared) : chromium.launch(LAUNCH());
}

/** Starts Chromium as a server that several test files connect to; `close()` stops it. */
export const browserServer = () => chromium.launchServer(LAUNCH());

/** Starts the dev server (www/, with its CSP header); `base` is its address. */
export async function devServer() {
  const server = await serve({ port: 0 });
  return { base: `http://127.0.0.1:${server.address().port}/`, close: () => new Promise((ok) => server.close(ok)) };
}

/**
 * Serves site/ (what `make site` publishes) as a static host would: a copy
 * under the sub-path /`prefix`/ of a temporary folder, served by
 * `python3 -m http.server` (no header of ours: no CSP, no framing
 * protection). `base` is the page's sub-path address.
 */
export async function siteServer({ prefix = 'nestedq' } = {}) {
  if (!existsSync(join(SITE, 'index.html'))) throw new Error(`${SITE} has no index.html: run make site first`);
  const root = mkdtempSync(join(tmpdir(), 'nestedq-site-'));
  cpSync(SITE, join(root, prefix), { recursive: true });
  const server = spawn('python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1', '--directory', root], { stdio: ['ignore', 'pipe', 'ignore'] });
  const port = await new Promise((ok, fail) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/port (\d+)/);
      if (m) ok(Number(m[1]));
    });
    server.on('error', (e) => fail(new Error(`python3 -m http.server: ${e.message}`)));
    server.on('exit', (code) => fail(new Error(`python3 -m http.server exited (${code}) before serving: ${out}`)));
  });
  return {
    base: `http://127.0.0.1:${port}/${prefix}/`,
    async close() {
      server.kill();
      rmSync(root, { recursive: true, force: true });
    },
  };
}

/** `server` and a browser: the environment a test file runs in; `close()` stops what this file started. */
async function withBrowser(server) {
  const b = await browser();
  return {
    base: server.base,
    browser: b,
    async close() {
      await b.close();
      await server.close();
    },
  };
}

/** The dev server (www/, with its CSP header) and a browser (shared ones when scripts/e2e.mjs runs the files). */
export async function start() {
  return withBrowser(process.env.NESTEDQ_E2E_BASE ? { base: process.env.NESTEDQ_E2E_BASE, close() {} } : await devServer());
}

/**
 * site/ on a plain static server under a sub-path (siteServer) and a
 * browser; `base` is the page's sub-path address.
 */
export async function startSite() {
  return withBrowser(process.env.NESTEDQ_E2E_SITE ? { base: process.env.NESTEDQ_E2E_SITE, close() {} } : await siteServer());
}

/**
 * The native CLI run with `args`, as execFileSync(...cliCommand(...args), options)
 * takes it: the binary make test built (NESTEDQ_CLI: test-native's build,
 * which test-e2e reuses) or else `cargo run --release`.
 */
export const cliCommand = (...args) => (process.env.NESTEDQ_CLI
  ? [process.env.NESTEDQ_CLI, args]
  : ['cargo', ['run', '--release', '--quiet', '--', ...args]]);

/** A phone: 390 × 844 CSS pixels, touch, a mobile viewport (the page's meta viewport applies). */
export const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 3 };

const DESKTOP = { viewport: { width: 1400, height: 1000 } };
/** Per browser, the desktop context its plain pages share (one file's tests). */
const desktops = new WeakMap();
/** The contexts open() made for one page (a device or permissions of its own). */
const own = new WeakSet();

/**
 * A fresh page at `url`, ready once the engine has loaded. A desktop page
 * without permissions opens in the context this file's other such pages
 * share, so that it finds the page's modules and the engine already
 * compiled (a new context for every page cost 0.56 CPU-s more per page);
 * the page stores nothing, so pages see nothing of each other. A `device`
 * or `permissions` get a context of their own. `close()` (or
 * closePage(page)) closes what open() made: the page, or its own context.
 * `context` is the page's context, shared unless a device or permissions
 * were asked for: close the page, never a shared context.
 */
export async function open(browser, url, { permissions = [], device } = {}) {
  let context;
  if (device || permissions.length) {
    context = await browser.newContext({ ...(device ?? DESKTOP), acceptDownloads: true });
    own.add(context);
    if (permissions.length) await context.grantPermissions(permissions, { origin: new URL(url).origin });
  } else {
    if (!desktops.has(browser)) desktops.set(browser, browser.newContext({ ...DESKTOP, acceptDownloads: true }));
    context = await desktops.get(browser);
  }
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]');
  return { page, errors, context, close: () => closePage(page) };
}

/** Closes what open() made for `page`: its own context, or the page alone. */
export async function closePage(page) {
  const context = page.context();
  if (own.has(context)) await context.close();
  else await page.close();
}

export const text = (page, sel) => page.locator(sel).textContent();
export const value = (page, sel) => page.locator(sel).inputValue();

/** The page's step count as a number. */
export async function steps(page) {
  return Number((await page.locator('#stat-steps').evaluate((e) => e.value)).replace(/\D/g, ''));
}

/**
 * Runs exactly `n` steps through the page's "Run" control and waits for them:
 * 30 s, and 1 s more per 5,000 steps (a long run on a loaded machine, with
 * other test files sharing the browser, is slow, not wrong).
 */
export async function runSteps(page, n) {
  const before = await page.evaluate(() => window.playground.experiment.handle.steps());
  await page.fill('#run-n', String(n));
  await page.click('#run-n-button');
  const timeout = 30_000 + Math.ceil(n / 5);
  await page.waitForFunction((t) => window.playground.experiment.handle.steps() === t && !window.playground.runner.busy, before + n, { timeout });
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

/** The configuration the page's share link holds, decoded by the page's engine. */
export const linked = (page) => page.evaluate(async () => {
  const m = await import('/pkg/nestedq.js');
  return JSON.parse(m.decodeLink(location.hash));
});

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
 * The share-link hash of preset `name` as a version-1 configuration (the
 * paper-literal learner, no walls: what every link made before version 2 held).
 */
export async function versionOneLinkFor(page, name) {
  const v1 = await presetConfig(page, name);
  v1.version = 1;
  delete v1.learner.initial_q;
  delete v1.learner.crystallise;
  delete v1.world.walls;
  return linkFor(page, v1);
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
