// One seed of the Seeds panel, in its own Web Worker with its own instance
// of the engine (the same wasm-bindgen module the page loads). It runs the
// experiment of a share link with the seed replaced, every phase at its
// length, in slices, posting its progress; then posts its row and is
// terminated by the pool (never reused: wasm memory only grows).
// In: { link, index, of, slice, fail }. Out: { type: 'progress', steps,
// total } …, then { type: 'row', row } or { type: 'error', message }.
// `fail` is the test-only way to make a worker fail: honoured only when the
// engine was built with its test hooks (SeedRun.forcePanic), never in site/.
import init, { SeedRun, lastPanic } from '../../pkg/nestedq.js';

/** Steps between two progress messages. */
const SLICE = 50_000;

self.onmessage = async ({ data }) => {
  const { link, index, of, slice = SLICE, fail = false } = data;
  let run = null;
  try {
    await init();
    run = new SeedRun(link, index, of);
    const total = run.total();
    self.postMessage({ type: 'progress', steps: 0, total });
    if (fail && typeof run.forcePanic === 'function') run.forcePanic(`test hook: seed ${run.seed()} was made to fail`);
    while (!run.advance(slice)) {
      self.postMessage({ type: 'progress', steps: run.steps(), total });
    }
    self.postMessage({ type: 'progress', steps: total, total });
    self.postMessage({ type: 'row', row: run.row() });
  } catch (e) {
    let panic = null;
    try { panic = lastPanic() ?? null; } catch { /* the instance is gone */ }
    self.postMessage({ type: 'error', message: panic ?? (e instanceof WebAssembly.RuntimeError ? `the engine trapped: ${e.message}` : e?.message ?? String(e)) });
  }
};
