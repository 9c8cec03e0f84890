// Browser benchmark of the Seeds panel (`make bench-seeds`), in headless
// Chromium through the page itself (its panel, pool and workers):
//   1. 16 seeds × 200 k eq16 steps on 2 workers against 1, main view
//      paused: the speed-up (issue 11's target: ≥ 1.7 on 2 cores);
//   2. the main view's frame rate at "fast" while max(1, cores − 1)
//      workers run (target: ≥ 30 frames/s);
//   3. memory for 8 seeds of the 8 × 8 rooms world at its length: each
//      worker's wasm memory at its end (its peak: it never shrinks) and the
//      page's JS heap with the rows held;
//   4. `four-rooms` at its length: one seed on one worker (issue 27's
//      target: ≤ 20 s), then two seeds on two workers, with each worker's
//      wasm memory (target: ≤ 64 MiB). FOUR_ROOMS_ONLY=1 runs only this.
// Medians over RUNS runs; the load average is printed before and after, as
// other work on the machine disturbs the ratio. A benchmark, not a test.
import { loadavg, cpus } from 'node:os';
import { start, open } from '../tests/e2e/helpers.mjs';

const RUNS = Number(process.env.RUNS ?? 3);
const SEEDS = 16;
const STEPS = 200_000;
const FPS_SECONDS = Number(process.env.FPS_SECONDS ?? 5);
/** RATIO_ONLY=1: only the speed-up (part 1), to repeat it when the machine is quiet. */
const RATIO_ONLY = process.env.RATIO_ONLY === '1';
const FOUR_ROOMS_ONLY = process.env.FOUR_ROOMS_ONLY === '1';

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
const load = () => loadavg().map((x) => x.toFixed(2)).join(' ');
const MiB = (b) => `${(b / 2 ** 20).toFixed(1)} MiB`;

/** The share-link hash of preset `name` with its phases scaled to `steps` in all (null: as it is). */
async function linkOf(page, name, steps) {
  return page.evaluate(async ({ name, steps }) => {
    const m = await import('/pkg/nestedq.js');
    await m.default();
    const c = JSON.parse(m.presetJson(name));
    if (steps !== null) for (const p of c.phases) p.steps = Math.round(steps / c.phases.length);
    return m.encodeLink(JSON.stringify(c));
  }, { name, steps });
}

/** Runs the panel with `n` seeds on `workers` workers; resolves with seconds and the pool's states. */
function runPanel(page, n, workers) {
  return page.evaluate(async ({ n, workers }) => {
    const { seeds } = window.playground;
    document.querySelector('#seeds-n').value = String(n);
    document.querySelector('#seeds-workers').value = String(workers);
    const t0 = performance.now();
    seeds.run();
    await new Promise((ok) => seeds.pool.addEventListener('done', ok, { once: true }));
    return {
      seconds: (performance.now() - t0) / 1000,
      memory: seeds.pool.states.map((s) => s.memory),
      failed: seeds.pool.states.filter((s) => s.status === 'failed').map((s) => s.error),
      heap: performance.memory ? performance.memory.usedJSHeapSize : null,
      rowBytes: JSON.stringify(seeds.results.rows).length,
    };
  }, { n, workers });
}

console.log(`nestedq Seeds panel benchmark: ${cpus().length} cores, load average before ${load()}`);
const env = await start();
try {
  const { page, errors } = await open(env.browser, env.base);
  const ua = await page.evaluate(() => `${navigator.userAgent.match(/Chrome\/[\d.]+/)?.[0]} headless, hardwareConcurrency ${navigator.hardwareConcurrency}`);
  console.log(ua);

  if (FOUR_ROOMS_ONLY) {
    await fourRooms(page);
    process.exit(0);
  }
  // 1. Speed-up, main view paused (the page never plays here).
  await page.goto(`${env.base}#${await linkOf(page, 'eq16', STEPS)}`);
  await page.waitForSelector('body[data-ready="1"]');
  const times = { 1: [], 2: [] };
  for (let r = 0; r < RUNS; r++) {
    for (const w of [1, 2]) {
      const res = await runPanel(page, SEEDS, w);
      if (res.failed.length) throw new Error(`seeds failed: ${res.failed.join('; ')}`);
      times[w].push(res.seconds);
      console.log(`  run ${r + 1}: ${w} worker${w > 1 ? 's' : ''} ${res.seconds.toFixed(2)} s (load ${load()})`);
    }
  }
  const t1 = median(times[1]);
  const t2 = median(times[2]);
  console.log(`${SEEDS} seeds × ${STEPS / 1000} k eq16 steps, median of ${RUNS}: 1 worker ${t1.toFixed(2)} s (${((SEEDS * STEPS) / t1 / 1e6).toFixed(2)} M steps/s), 2 workers ${t2.toFixed(2)} s; ratio ${(t1 / t2).toFixed(2)} (target ≥ 1.7: ${t1 / t2 >= 1.7 ? 'met' : 'NOT met'})`);
  // Other work on the machine slows either half of a pair: the fastest of each and the paired ratios say how much.
  console.log(`  fastest: 1 worker ${Math.min(...times[1]).toFixed(2)} s, 2 workers ${Math.min(...times[2]).toFixed(2)} s, ratio ${(Math.min(...times[1]) / Math.min(...times[2])).toFixed(2)}; paired ratios ${times[1].map((t, i) => (t / times[2][i]).toFixed(2)).join(', ')}`);

  if (RATIO_ONLY) {
    console.log(`load average after ${load()}`);
    console.log(JSON.stringify({ ratio: t1 / t2, one_worker_s: times[1], two_workers_s: times[2] }));
  } else await framesAndMemory(page, errors, { t1, t2, times });
} finally {
  await env.close();
}

async function framesAndMemory(page, errors, { t1, t2, times }) {
  // 2. Frame rate of the main view at "fast" while max(1, cores − 1) workers run seeds.
  const workers = await page.evaluate(() => Math.max(1, (navigator.hardwareConcurrency || 2) - 1));
  const fpsRuns = [];
  for (let r = 0; r < RUNS; r++) {
    fpsRuns.push(await page.evaluate(async ({ workers, seconds }) => {
      const { runner, seeds } = window.playground;
      document.querySelector('#seeds-n').value = '64';
      document.querySelector('#seeds-workers').value = String(workers);
      seeds.run();
      runner.speed = 'fast';
      runner.play();
      await new Promise((ok) => setTimeout(ok, 500));
      const f0 = runner.frames;
      const t0 = performance.now();
      await new Promise((ok) => setTimeout(ok, seconds * 1000));
      const fps = ((runner.frames - f0) * 1000) / (performance.now() - t0);
      const running = seeds.pool.running.size;
      runner.pause();
      seeds.cancel();
      return { fps, running };
    }, { workers, seconds: FPS_SECONDS }));
  }
  const fps = median(fpsRuns.map((r) => r.fps));
  console.log(`main view at "fast" while ${workers} worker${workers > 1 ? 's' : ''} run (${fpsRuns.map((r) => r.running).join(', ')} running at the end), median of ${RUNS} × ${FPS_SECONDS} s: ${fps.toFixed(1)} frames/s (target ≥ 30: ${fps >= 30 ? 'met' : 'NOT met'}); runs ${fpsRuns.map((r) => r.fps.toFixed(1)).join(', ')}`);
  await page.context().close();

  // 3. Memory: 8 seeds of rooms (8 × 8, recommended learner) at its length, in a fresh page.
  const fresh = await open(env.browser, env.base);
  await fresh.page.goto(`${env.base}#${await linkOf(fresh.page, 'rooms', null)}`);
  await fresh.page.waitForSelector('body[data-ready="1"]');
  const heap0 = await fresh.page.evaluate(() => (performance.memory ? performance.memory.usedJSHeapSize : null));
  const mem = await runPanel(fresh.page, 8, workers);
  if (mem.failed.length) throw new Error(`rooms seeds failed: ${mem.failed.join('; ')}`);
  console.log(`8 seeds of rooms (8 × 8, its default length each) on ${workers} worker${workers > 1 ? 's' : ''} in ${mem.seconds.toFixed(1)} s: wasm memory per worker at its end ${MiB(Math.min(...mem.memory))}–${MiB(Math.max(...mem.memory))} (at most ${workers} alive at once), rows held by the page ${(mem.rowBytes / 1024).toFixed(0)} KiB as JSON, page JS heap ${heap0 === null ? '–' : MiB(heap0)} → ${mem.heap === null ? '–' : MiB(mem.heap)}`);
  await fourRooms(fresh.page);
  console.log(`load average after ${load()}`);
  console.log(JSON.stringify({ ratio: t1 / t2, one_worker_s: times[1], two_workers_s: times[2], fps: fpsRuns, memory: mem.memory, row_bytes: mem.rowBytes, heap_before: heap0, heap_after: mem.heap }));
  if (errors.length || fresh.errors.length) console.log('page errors:', errors, fresh.errors);
  await fresh.context.close();
}

/** 4. `four-rooms` at its default length: 1 seed on 1 worker, then 2 on 2; seconds and wasm memory per worker. */
async function fourRooms(page) {
  await page.goto(`${(new URL(page.url())).origin}/#${await linkOf(page, 'four-rooms', null)}`);
  await page.waitForSelector('body[data-ready="1"]');
  for (const [n, w] of [[1, 1], [2, 2]]) {
    const times = [];
    let memory = [];
    for (let r = 0; r < RUNS; r++) {
      const res = await runPanel(page, n, w);
      if (res.failed.length) throw new Error(`four-rooms seeds failed: ${res.failed.join('; ')}`);
      times.push(res.seconds);
      memory = memory.concat(res.memory);
    }
    console.log(`four-rooms (its default length), ${n} seed${n > 1 ? 's' : ''} on ${w} worker${w > 1 ? 's' : ''}, median of ${RUNS}: ${median(times).toFixed(1)} s (runs ${times.map((t) => t.toFixed(1)).join(', ')}); wasm memory per worker at its end ${MiB(Math.min(...memory))}–${MiB(Math.max(...memory))} (load ${load()})`);
  }
}
