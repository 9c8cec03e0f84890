// The time-sliced learning loop. Every animation frame runs some primitive
// steps and then lets the views draw, so the page never freezes: at "max"
// the steps fill a fixed time budget per frame (measured, in chunks of about
// 1.5 ms), at the other speeds a fixed rate of steps per second.
// Slicing never changes a run: run(a) then run(b) equals run(a + b).
// A "run N steps" request reports its progress (steps done of the total,
// and an estimate of the time left from the rate so far) and can be
// cancelled between frames: the steps already taken stay.
// After the engine panics ('panic') the loop stops for good.
import { EnginePanic } from './experiment.js';

export const SPEEDS = {
  slow: 4, // steps per second: every move can be followed
  normal: 30,
  fast: 20_000, // the hierarchy forms in seconds (in the paper's world its position skills by ~50k steps, its panel finders by ~60k)
  max: Infinity, // as many as fit in BUDGET_MS per frame
};

/** Milliseconds of learning per frame at max speed (of ~16.7 at 60 Hz). */
const BUDGET_MS = 11;
const CHUNK_MS = 1.5;

export class Runner extends EventTarget {
  constructor(experiment) {
    super();
    this.exp = experiment;
    this.playing = false;
    this.speed = 'fast'; // a newcomer pressing play sees skills form within seconds
    this.owed = 0; // fractional steps carried between frames
    this.chunk = 1000; // steps per chunk at max speed, adapted
    this.pending = 0; // steps left of a "run N steps" request
    this.pendingDone = null;
    this.request = null; // { total, done, started } of the pending request
    this.last = performance.now();
    this.frames = 0; // animation frames since load (for the benchmark)
    this.halted = false; // the engine panicked: no more steps, no more frames
    experiment.addEventListener('panic', () => {
      this.halted = true;
      this.playing = false;
      this.cancel();
    });
    requestAnimationFrame((t) => this.frame(t));
  }

  play() {
    if (this.playing) return;
    this.playing = true;
    this.owed = 0;
    this.dispatchEvent(new Event('state'));
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.dispatchEvent(new Event('state'));
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  /** One primitive step now (pauses first). */
  stepOnce() {
    this.pause();
    if (this.halted) return;
    this.exp.run(1);
    this.dispatchEvent(new Event('advanced'));
    this.dispatchEvent(new Event('idle'));
  }

  /** Exactly `n` more steps, spread over frames at max speed; resolves when done or cancelled. */
  runExactly(n) {
    this.pause();
    if (this.pending === 0) this.request = { total: 0, done: 0, started: performance.now() };
    this.pending += n;
    this.request.total += n;
    this.dispatchEvent(new Event('state'));
    return new Promise((ok) => {
      const prev = this.pendingDone;
      this.pendingDone = () => {
        prev?.();
        ok();
      };
    });
  }

  /** Stops a pending "run N" between two frames; the steps it took stay. */
  cancel() {
    const was = this.pending > 0;
    this.pending = 0;
    this.request = null;
    const done = this.pendingDone;
    this.pendingDone = null;
    if (was) {
      this.dispatchEvent(new Event('state'));
      this.dispatchEvent(new Event('idle'));
    }
    done?.();
  }

  get busy() {
    return this.pending > 0;
  }

  /**
   * Where a pending "run N" stands: steps done and total, milliseconds
   * since it began and the estimated milliseconds left (null until a few
   * frames have measured the rate); null when none is pending.
   */
  get progress() {
    const r = this.request;
    if (!r || this.pending === 0) return null;
    const elapsed = performance.now() - r.started;
    const left = r.total - r.done;
    const eta = r.done > 0 && elapsed > 150 ? (left * elapsed) / r.done : null;
    return { done: r.done, total: r.total, elapsed, eta };
  }

  frame(now) {
    if (this.halted) return;
    try {
      this.advance(now);
    } catch (e) {
      if (e instanceof EnginePanic) return; // 'panic' has halted the loop
      throw e;
    }
    requestAnimationFrame((t) => this.frame(t));
  }

  /** One frame: the steps owed, then the 'frame' event for the views. */
  advance(now) {
    const dt = Math.min(now - this.last, 250);
    this.last = now;
    this.frames++;
    let ran = 0;
    if (this.pending > 0) {
      ran = this.fill(now, this.pending);
      this.pending -= ran;
      this.request.done += ran;
      if (this.pending === 0) {
        const done = this.pendingDone;
        this.pendingDone = null;
        this.request = null;
        this.dispatchEvent(new Event('state'));
        this.dispatchEvent(new Event('idle'));
        done?.();
      }
    } else if (this.playing) {
      const rate = SPEEDS[this.speed];
      if (rate === Infinity) ran = this.fill(now, Infinity);
      else {
        this.owed += (rate * dt) / 1000;
        const n = Math.floor(this.owed);
        this.owed -= n;
        if (n > 0) this.exp.run(n);
        ran = n;
      }
    }
    if (ran > 0) this.dispatchEvent(new Event('advanced'));
    this.dispatchEvent(new CustomEvent('frame', { detail: now }));
  }

  /** Runs chunks until the frame's budget is spent or `limit` steps ran. */
  fill(start, limit) {
    const t0 = performance.now();
    let ran = 0;
    while (ran < limit) {
      const n = Math.min(this.chunk, limit - ran);
      const c0 = performance.now();
      this.exp.run(n);
      const took = performance.now() - c0;
      ran += n;
      if (n === this.chunk) {
        const ideal = took > 0.05 ? (this.chunk * CHUNK_MS) / took : this.chunk * 2;
        this.chunk = Math.max(16, Math.min(200_000, Math.round(0.7 * this.chunk + 0.3 * ideal)));
      }
      if (performance.now() - t0 + CHUNK_MS > BUDGET_MS) break;
    }
    return ran;
  }
}
