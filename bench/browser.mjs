// Browser benchmark of the playground (`make bench-browser`): learning speed
// and frame rate of the page at max speed in headless Chromium, against a
// bare run() loop in the same page as the baseline. Medians over RUNS runs
// of SECONDS each, after WARMUP steps of eq16 so the hierarchy has formed
// (as `make bench` does natively). Then each of eq16, `rooms` and
// `four-rooms` opened fresh from its link at max speed: steps per second over
// its first FRESH_SECONDS, learning from nothing with every view drawing, the
// median of FRESH_RUNS page opens. A benchmark, not a test: it asserts nothing.
import { start, open, closePage, presetConfig, linkFor } from '../tests/e2e/helpers.mjs';

const RUNS = Number(process.env.RUNS ?? 5);
const SECONDS = Number(process.env.SECONDS_PER_RUN ?? 3);
const WARMUP = 200_000;
const FRESH_SECONDS = Number(process.env.FRESH_SECONDS ?? 8);
const FRESH_RUNS = Number(process.env.FRESH_RUNS ?? 3);

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
const M = (x) => `${(x / 1e6).toFixed(2)} M`;

const env = await start();
try {
  const { page, errors } = await open(env.browser, env.base);
  await page.evaluate((n) => window.playground.runner.runExactly(n), WARMUP);
  await page.selectOption('#speed', 'max');

  const pageRuns = [];
  for (let r = 0; r < RUNS; r++) {
    pageRuns.push(await page.evaluate(async (seconds) => {
      const { experiment, runner } = window.playground;
      runner.play();
      await new Promise((ok) => setTimeout(ok, 300)); // let the chunk size settle
      const s0 = experiment.handle.steps();
      const f0 = runner.frames;
      const t0 = performance.now();
      await new Promise((ok) => setTimeout(ok, seconds * 1000));
      const s1 = experiment.handle.steps();
      const f1 = runner.frames;
      const t1 = performance.now();
      runner.pause();
      return { stepsPerSecond: ((s1 - s0) * 1000) / (t1 - t0), framesPerSecond: ((f1 - f0) * 1000) / (t1 - t0) };
    }, SECONDS));
  }

  // The baseline: a bare run() loop on a second handle of the same
  // experiment in the same page, nothing drawn.
  const bareRuns = [];
  for (let r = 0; r < RUNS; r++) {
    bareRuns.push(await page.evaluate(async ({ seconds, warmup }) => {
      const nq = await import('/pkg/nestedq.js');
      const p = new nq.Playground(window.playground.experiment.handle.configJson());
      p.run(warmup);
      const s0 = p.steps();
      const t0 = performance.now();
      while (performance.now() - t0 < seconds * 1000) p.run(50_000);
      const rate = ((p.steps() - s0) * 1000) / (performance.now() - t0);
      p.free();
      return rate;
    }, { seconds: SECONDS, warmup: WARMUP }));
  }

  // Opened fresh: each preset under its own learner (eq16 paper-literal,
  // rooms and four-rooms recommended).
  const fresh = {};
  for (const preset of ['eq16', 'rooms', 'four-rooms']) {
    const hash = await linkFor(page, await presetConfig(page, preset));
    const rates = [];
    for (let r = 0; r < FRESH_RUNS; r++) {
      const opened = await open(env.browser, env.base + hash);
      await opened.page.selectOption('#speed', 'max');
      rates.push(await opened.page.evaluate(async (seconds) => {
        const { experiment, runner } = window.playground;
        const s0 = experiment.handle.steps();
        const t0 = performance.now();
        runner.play();
        await new Promise((ok) => setTimeout(ok, seconds * 1000));
        const rate = ((experiment.handle.steps() - s0) * 1000) / (performance.now() - t0);
        runner.pause();
        return rate;
      }, FRESH_SECONDS));
      errors.push(...opened.errors);
      await closePage(opened.page);
    }
    fresh[preset] = { median: median(rates), runs: rates };
  }

  const steps = median(pageRuns.map((r) => r.stepsPerSecond));
  const fps = median(pageRuns.map((r) => r.framesPerSecond));
  const bare = median(bareRuns);
  const ua = await page.evaluate(() => navigator.userAgent.match(/Chrome\/[\d.]+/)?.[0] ?? navigator.userAgent);
  console.log(`nestedq playground, ${ua} headless, eq16 after ${WARMUP} steps, median of ${RUNS} × ${SECONDS} s`);
  console.log(`  page at max speed:  ${M(steps)} steps/s at ${fps.toFixed(1)} frames/s`);
  console.log(`  bare run() loop:    ${M(bare)} steps/s`);
  console.log(`  ratio page / bare:  ${(steps / bare).toFixed(2)}`);
  console.log(`  targets: ≥ 1 M steps/s ${steps >= 1e6 ? 'met' : 'NOT met'}, ≥ 30 frames/s ${fps >= 30 ? 'met' : 'NOT met'}`);
  for (const [preset, f] of Object.entries(fresh)) {
    console.log(`  opened fresh, ${preset}: ${M(f.median)} steps/s over its first ${FRESH_SECONDS} s (median of ${FRESH_RUNS})`);
  }
  console.log(JSON.stringify({ fresh, page_steps_per_second: steps, page_frames_per_second: fps, bare_steps_per_second: bare, ratio: steps / bare, runs: pageRuns, bare_runs: bareRuns }));
  if (errors.length) console.log('page errors:', errors);
  await page.context().close();
} finally {
  await env.close();
}
