// The README's picture of the playground, docs/img/playground.png: the real
// page (www/, served by the dev server on a free port) in Debian's headless
// Chromium at 1280 × 800, eq16 after a few seconds of play at the default
// speed. Needs `make wasm setup-npm` first; then
//   node scripts/screenshot.mjs [out.png] [seconds]
// (CHROMIUM=/path overrides /usr/bin/chromium).
import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from './serve.mjs';

const out = process.argv[2] ?? fileURLToPath(new URL('../docs/img/playground.png', import.meta.url));
const seconds = Number(process.argv[3] ?? 4);

const server = await serve({ port: 0 });
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`http://127.0.0.1:${server.address().port}/`);
  await page.waitForSelector('body[data-ready="1"]');
  await page.click('#play');
  await page.waitForTimeout(seconds * 1000);
  await page.click('#play');
  // No focus ring or hover on Play; let the analysis views catch up with the last steps.
  await page.evaluate(() => document.activeElement?.blur());
  await page.mouse.move(0, 0);
  await page.waitForTimeout(1000);
  mkdirSync(dirname(out), { recursive: true });
  await page.screenshot({ path: out });
  console.log(`${out}: ${await page.evaluate(() => window.playground.experiment.handle.steps())} steps`);
} finally {
  await browser.close();
  server.close();
}
