// One seed of the Seeds panel, in its own Web Worker with its own instance
// of the engine (the same wasm-bindgen module the page loads). It runs the
// experiment of a share link with the seed replaced, every phase at its
// length, in slices, posting its progress; then posts its row and frees the
// run. The pool may send it the next seed of the same run (the same world,
// so the instance's memory, which only grows, stays one seed's) and
// terminates it when the run is over or its seed failed.
// The compiled engine (a WebAssembly.Module, the page's own:
// ../engineModule.js) comes in the message, so no worker compiles it.
// In: { link, index, of, module, slice, fail }. Out: { type: 'progress', steps,
// total } …, then { type: 'row', row, memory } (memory: the instance's bytes,
// which only grow, so its peak) or { type: 'error', message }.
// `fail` is the test-only way to make a worker fail: honoured only when the
// engine was built with its test hooks (SeedRun.forcePanic), never in site/.
import init, { SeedRun, lastPanic } from '../../pkg/nestedq.js';

/** Steps between two progress messages. */
const SLICE = 50_000;

/** This worker's engine instance, made by its first seed and kept for the next ones. */
let instance = null;

self.onmessage = async ({ data }) => {
  const { link, index, of, module, slice = SLICE, fail = false } = data;
  let run = null;
  let wasm = null;
  try {
    wasm = instance ??= await init({ module_or_path: module });
    run = new SeedRun(link, index, of);
    const total = run.total();
    self.postMessage({ type: 'progress', steps: 0, total });
    if (fail && typeof run.forcePanic === 'function') run.forcePanic(`test hook: seed ${run.seed()} was made to fail`);
    while (!run.advance(slice)) {
      self.postMessage({ type: 'progress', steps: run.steps(), total });
    }
    self.postMessage({ type: 'progress', steps: total, total });
    self.postMessage({ type: 'row', row: run.row(), memory: wasm.memory.buffer.byteLength });
    run.free();
  } catch (e) {
    let panic = null;
    try { panic = lastPanic() ?? null; } catch { /* the instance is gone */ }
    self.postMessage({ type: 'error', message: panic ?? (e instanceof WebAssembly.RuntimeError ? `the engine trapped: ${e.message}` : e?.message ?? String(e)) });
  }
};
