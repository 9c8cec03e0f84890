// Runs seeds in Web Workers, at most `workers` at a time (./worker.js, each
// its own engine instance). A worker whose seed finished takes the next
// queued seed of the same run — the same world, so its memory (a wasm
// instance's never shrinks) stays what one seed needs — and is terminated
// when the queue is empty, when its seed fails or on cancel: never kept for
// another run. A failed worker's message goes to its seed; the others carry
// on. Events (detail = the seed's state):
//   'progress'  a seed advanced;  'row'  a seed finished (state.row);
//   'failed'    a seed's worker failed (state.error);
//   'done'      every seed finished or failed (not after cancel()).
const WORKER_URL = new URL('./worker.js', import.meta.url);

export class SeedPool extends EventTarget {
  /**
   * `link`: the experiment (engine link, no page parameters); `seeds`: the
   * seeds s…s+N−1 (the index of each is its place in the list); `workers`:
   * how many run at once; `module`: the compiled engine for the workers;
   * `failSeed`: a seed made to fail (test hook).
   */
  constructor({ link, seeds, workers, module, failSeed = null }) {
    super();
    this.link = link;
    this.workers = Math.max(1, Math.min(workers, seeds.length));
    this.failSeed = failSeed;
    this.states = seeds.map((seed, index) => ({ seed, index, status: 'queued', steps: 0, total: null, row: null, error: null }));
    this.running = new Map(); // index -> Worker
    this.next = 0;
    this.started = null;
    this.cancelled = false;
    /** The engine's compiled module, for the workers. */
    this.module = module;
  }

  start() {
    this.started = performance.now();
    while (this.running.size < this.workers && this.next < this.states.length) this.launch(this.states[this.next++]);
  }

  launch(state) {
    const worker = new Worker(WORKER_URL, { type: 'module' });
    worker.onmessage = ({ data }) => {
      const current = worker.seedState;
      if (data.type === 'progress') {
        current.steps = data.steps;
        current.total = data.total;
        this.emit('progress', current);
      } else if (data.type === 'row') {
        current.status = 'done';
        current.row = data.row;
        current.memory = data.memory;
        this.finish(current, 'row');
      } else if (data.type === 'error') {
        this.fail(current, data.message);
      }
    };
    // A worker that could not start or died (e.g. out of memory) without a message of its own.
    worker.onerror = (e) => {
      e.preventDefault();
      this.fail(worker.seedState, e.message || 'the worker stopped (out of memory?)');
    };
    this.assign(worker, state);
  }

  /** Starts `state`'s seed on `worker` (a new one, or one whose seed finished). */
  assign(worker, state) {
    worker.seedState = state;
    this.running.set(state.index, worker);
    state.status = 'running';
    worker.postMessage({ link: this.link, index: state.index, of: this.states.length, module: this.module, fail: state.seed === this.failSeed });
  }

  fail(state, message) {
    if (state.status !== 'running') return;
    state.status = 'failed';
    state.error = message;
    this.finish(state, 'failed');
  }

  finish(state, type) {
    const worker = this.running.get(state.index);
    this.running.delete(state.index);
    this.emit(type, state);
    if (this.cancelled) return worker?.terminate();
    const more = this.next < this.states.length;
    // A failed worker's instance may be broken (a trap): it is never reused.
    if (more && type === 'row' && worker) this.assign(worker, this.states[this.next++]);
    else {
      worker?.terminate();
      if (more) this.launch(this.states[this.next++]);
      else if (this.running.size === 0) this.emit('done', null);
    }
  }

  /** Terminates every running worker; queued seeds never start. */
  cancel() {
    this.cancelled = true;
    for (const w of this.running.values()) w.terminate();
    this.running.clear();
    for (const s of this.states) if (s.status === 'running' || s.status === 'queued') s.status = 'cancelled';
  }

  get finished() {
    return this.states.every((s) => s.status === 'done' || s.status === 'failed');
  }

  /** Steps done and to do over every seed, and the estimated seconds left (null until measurable). */
  progress() {
    const known = this.states.find((s) => s.total !== null)?.total ?? null;
    const total = known === null ? null : known * this.states.length;
    const done = this.states.reduce((a, s) => a + (s.status === 'failed' ? (s.total ?? known ?? 0) : s.steps), 0);
    const seconds = (performance.now() - this.started) / 1000;
    const left = total === null || done === 0 || seconds <= 0 ? null : ((total - done) * seconds) / done;
    return { done, total, left };
  }

  emit(type, state) {
    this.dispatchEvent(new CustomEvent(type, { detail: state }));
  }
}
