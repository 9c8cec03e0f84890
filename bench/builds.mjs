// Engine speed of WebAssembly builds side by side (`make bench-site`): each
// build's bare run() loop on eq16 in the same headless Chromium page, after
// WARMUP steps so the hierarchy has formed, in interleaved rounds so that
// load on the machine falls on every build alike. Medians over RUNS rounds
// of SECONDS each, and each build's ratio to the first: the median of the
// per-round ratios (a round's builds run back to back, so a change in load
// between rounds cancels out). A benchmark, not a test: it asserts nothing.
//   node bench/builds.mjs [name=dir ...]   (default: dev=www/pkg site=site/pkg)
// Each dir holds a wasm-bindgen `--target web` output (nestedq.js, nestedq_bg.wasm).
import { cpSync, existsSync, mkdtempSync, rmSync, statSync, writeFileSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from '../tests/e2e/helpers.mjs';
import { serve } from '../scripts/serve.mjs';

const RUNS = Number(process.env.RUNS ?? 15);
const SECONDS = Number(process.env.SECONDS_PER_RUN ?? 1);
const WARMUP = 200_000;

const args = process.argv.slice(2);
const builds = (args.length ? args : ['dev=www/pkg', 'site=site/pkg']).map((a) => {
  const [name, dir] = a.includes('=') ? a.split('=') : [a, a];
  const wasm = join(dir, 'nestedq_bg.wasm');
  if (!existsSync(wasm)) {
    console.error(`${a}: no ${wasm} (build it first: make wasm, make site)`);
    process.exit(2);
  }
  return { name, dir, bytes: statSync(wasm).size, gzip: gzipSync(readFileSync(wasm), { level: 9 }).length };
});

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

const root = mkdtempSync(join(tmpdir(), 'nestedq-builds-'));
builds.forEach((b, i) => cpSync(b.dir, join(root, `b${i}`), { recursive: true }));
writeFileSync(join(root, 'index.html'), '<!doctype html><title>builds</title>\n');
const server = await serve({ port: 0, root });
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage();
  await page.goto(`http://127.0.0.1:${server.address().port}/`);
  // One instance per build, each trained to WARMUP steps.
  await page.evaluate(async ({ n, warmup }) => {
    window.runs = [];
    for (let i = 0; i < n; i++) {
      const m = await import(`/b${i}/nestedq.js`);
      await m.default();
      const p = new m.Playground(m.presetJson('eq16'));
      p.run(warmup);
      window.runs.push(p);
    }
  }, { n: builds.length, warmup: WARMUP });
  const rates = builds.map(() => []);
  for (let r = 0; r < RUNS; r++) {
    for (let i = 0; i < builds.length; i++) {
      rates[i].push(await page.evaluate(({ i, seconds }) => {
        const p = window.runs[i];
        const s0 = p.steps();
        const t0 = performance.now();
        while (performance.now() - t0 < seconds * 1000) p.run(50_000);
        return ((p.steps() - s0) * 1000) / (performance.now() - t0);
      }, { i, seconds: SECONDS }));
    }
  }
  const ua = await page.evaluate(() => navigator.userAgent.match(/Chrome\/[\d.]+/)?.[0] ?? navigator.userAgent);
  console.log(`nestedq engine builds, ${ua} headless, eq16 bare run() after ${WARMUP} steps, median of ${RUNS} interleaved rounds × ${SECONDS} s`);
  const kb = (x) => `${(x / 1000).toFixed(0)} kB`;
  for (let i = 0; i < builds.length; i++) {
    const b = builds[i];
    b.median = median(rates[i]);
    b.ratio = median(rates[i].map((x, r) => x / rates[0][r]));
    console.log(`  ${b.name.padEnd(12)} ${kb(b.bytes).padStart(7)} (gzip -9 ${kb(b.gzip).padStart(6)})  ${(b.median / 1e6).toFixed(2)} M steps/s  ×${b.ratio.toFixed(3)} of ${builds[0].name}`);
  }
  console.log(JSON.stringify(builds.map((b, i) => ({ ...b, runs: rates[i] }))));
} finally {
  await browser.close();
  await new Promise((ok) => server.close(ok));
  rmSync(root, { recursive: true, force: true });
}
