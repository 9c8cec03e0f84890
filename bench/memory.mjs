// Memory of a long run in the browser (docs/guide.md "Limits and guarantees"): runs
// a preset (eq16 unless named) for 10^8 steps in headless Chromium through
// the wasm boundary and prints the WebAssembly memory (which only ever
// grows, so its final size is the peak) and the JS heap at each decade.
// `node bench/memory.mjs [steps] [preset]` after `make wasm setup-npm` (or `make bench-memory`).
import { chromium } from 'playwright-core';
import { serve } from '../scripts/serve.mjs';

const steps = Number(process.argv[2] ?? 1e8);
const preset = process.argv[3] ?? 'eq16';
const server = await serve({ port: 0 });
const origin = `http://127.0.0.1:${server.address().port}`;
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run', '--enable-precise-memory-info'],
});
try {
  const page = await browser.newPage();
  await page.route(`${origin}/memory.html`, (route) =>
    route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>memory</title>' }));
  await page.goto(`${origin}/memory.html`);
  const rows = await page.evaluate(async ({ steps, preset }) => {
    const m = await import('/pkg/nestedq.js');
    const wasm = await m.default();
    const config = JSON.parse(m.presetJson(preset));
    config.seed = 1;
    const p = new m.Playground(JSON.stringify(config));
    const rows = [];
    let done = 0;
    let next = 1000;
    const t0 = performance.now();
    while (done < steps) {
      const target = Math.min(next, steps);
      while (done < target) {
        const n = Math.min(1e6, target - done);
        p.run(n);
        done += n;
      }
      rows.push({
        steps: done,
        wasm_mib: wasm.memory.buffer.byteLength / 2 ** 20,
        js_heap_mib: performance.memory ? performance.memory.usedJSHeapSize / 2 ** 20 : null,
        seconds: (performance.now() - t0) / 1000,
      });
      next *= 10;
    }
    return rows;
  }, { steps, preset });
  console.log(`${preset}, seed 1, headless Chromium`);
  console.log('       steps  wasm memory (MiB)  JS heap (MiB)  elapsed (s)');
  for (const r of rows) {
    console.log(`${String(r.steps).padStart(12)}  ${r.wasm_mib.toFixed(1).padStart(17)}  ${(r.js_heap_mib ?? NaN).toFixed(1).padStart(13)}  ${r.seconds.toFixed(1).padStart(11)}`);
  }
  const last = rows.at(-1);
  console.log(`steps/s over the whole run: ${(last.steps / last.seconds / 1e6).toFixed(2)} M`);
} finally {
  await browser.close();
  server.close();
}
