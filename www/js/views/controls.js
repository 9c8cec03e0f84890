// Run controls: preset, play/pause, one step, speed, run N steps (with its
// progress, an estimate of the time left and a cancel button), resets,
// seed. Keyboard: space = play/pause, → = one step (not while typing).
import { el, select, int, intField } from '../dom.js';
import { SPEEDS } from '../loop.js';

export class Controls {
  constructor(root, { experiment, runner, report }) {
    this.exp = experiment;
    this.runner = runner;
    const presets = experiment.presetNames().map((n) => [n, n]);
    this.preset = select(presets, 'eq16', { id: 'preset', title: 'A preset experiment of the paper: eq16 (§3.1, Tables 1–4, Figs. 5–8), eq17/eq18 (§3.3 tasks), routes (§3.2), transfer (§3.3: eq17 then eq18 on the same learner); rooms (beyond the paper: two rooms of a larger grid joined by a doorway); four-rooms (beyond the paper: the field’s four rooms joined by one-cell hallways).' });
    const load = el('button', { id: 'load-preset', text: 'Load preset', title: 'Start a new run of the chosen preset (the seed is kept).' });
    this.playBtn = el('button', { id: 'play', class: 'primary', text: 'Play', title: 'Play / pause learning (space).' });
    const step = el('button', { id: 'step', text: 'Step', title: 'One primitive step (→).' });
    this.speed = select(Object.keys(SPEEDS).map((s) => [s, s]), runner.speed, { id: 'speed', title: 'slow: 4 steps/s, normal: 30 steps/s, fast: 20 000 steps/s (the default: skills form within seconds), max: as many as fit in each frame.' });
    this.n = el('input', { id: 'run-n', type: 'number', min: 1, max: 100000000, step: 1, value: 10000, title: 'How many primitive steps "Run" takes, exactly.' });
    this.runN = el('button', { id: 'run-n-button', text: 'Run', title: 'Run exactly this many steps, as fast as possible, then pause.' });
    this.bar = el('progress', { id: 'run-progress', max: 1, value: 0, 'aria-label': 'Steps of "Run" done' });
    this.barText = el('span', { id: 'run-progress-text', class: 'hint', 'aria-live': 'polite' });
    this.cancelRun = el('button', { id: 'run-cancel', class: 'small', text: 'Cancel', title: 'Stop "Run" now; the steps already taken stay.' });
    this.progressRow = el('div', { class: 'row run-progress', id: 'run-progress-row', hidden: true }, this.bar, this.barText, this.cancelRun);
    const resetL = el('button', { id: 'reset-learner', text: 'Reset learner', title: 'Forget everything learned (tables, statistics, step 0, first phase); the world goes on.' });
    const resetW = el('button', { id: 'reset-world', text: 'Reset world', title: 'Animat back to the start, initial configuration and first light, world RNG reseeded; what was learned is kept.' });
    this.seed = el('input', { id: 'seed', type: 'number', min: 0, step: 1, title: 'The seed of the run: the same seed and configuration give the same run, step for step. Changing it starts a new run.' });
    const fresh = el('button', { id: 'new-seed', text: 'New seed', title: 'Draw a fresh seed from the browser\'s entropy and start a new run.' });

    root.append(
      el('div', { class: 'row' }, el('label', { for: 'preset', text: 'Preset' }), this.preset, load),
      el('div', { class: 'row' }, this.playBtn, step, el('label', { for: 'speed', text: 'Speed' }), this.speed),
      el('div', { class: 'row' }, el('label', { for: 'run-n', text: 'Steps' }), this.n, this.runN),
      this.progressRow,
      el('div', { class: 'row' }, resetL, resetW),
      el('div', { class: 'row' }, el('label', { for: 'seed', text: 'Seed' }), this.seed, fresh),
      el('p', { class: 'hint', text: 'Keys: space = play/pause, → = one step.' }),
    );

    load.addEventListener('click', () => report(() => {
      const c = this.exp.presetConfig(this.preset.value);
      c.seed = this.exp.config.seed;
      runner.cancel();
      this.exp.load(c);
    }));
    this.playBtn.addEventListener('click', () => runner.toggle());
    step.addEventListener('click', () => runner.stepOnce());
    this.speed.addEventListener('change', () => { runner.speed = this.speed.value; });
    this.runN.addEventListener('click', () => report(() => {
      const n = Number(this.n.value);
      if (!Number.isInteger(n) || n < 1 || n > 1e8) throw new Error(`steps: must be an integer in [1, 100000000], got ${this.n.value}`);
      runner.runExactly(n);
    }));
    this.cancelRun.addEventListener('click', () => runner.cancel());
    runner.addEventListener('advanced', () => this.showProgress());
    resetL.addEventListener('click', () => { runner.cancel(); this.exp.resetLearner(); });
    resetW.addEventListener('click', () => this.exp.resetWorld());
    this.seed.addEventListener('change', () => report(() => {
      // A refused seed (an empty field too) keeps the run, and the field shows its seed again.
      this.newSeed(intField(this.seed, 'seed', 0, this.exp.limits().max_seed, this.exp.config.seed));
    }));
    fresh.addEventListener('click', () => report(() => this.newSeed(this.exp.freshSeed())));
    runner.addEventListener('state', () => this.sync());
    // A new run (a preset, a link, a snapshot, a seed): the fields show it.
    experiment.addEventListener('rebuild', () => { this.shownSeed = undefined; this.shownPreset = undefined; });
    document.addEventListener('keydown', (ev) => {
      const t = ev.target;
      if (t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement || t?.isContentEditable) return;
      if (ev.key === ' ' || ev.code === 'Space') { ev.preventDefault(); runner.toggle(); }
      else if (ev.key === 'ArrowRight') { ev.preventDefault(); runner.stepOnce(); }
    });
  }

  /** A new run of this experiment with seed `s` (a valid seed). */
  newSeed(s) {
    this.runner.cancel();
    this.exp.load({ ...this.exp.config, seed: s });
  }

  /** Reflects the experiment and the runner's state. */
  sync() {
    this.playBtn.textContent = this.runner.playing ? 'Pause' : 'Play';
    this.playBtn.classList.toggle('playing', this.runner.playing);
    this.runN.disabled = this.runner.busy;
    this.runN.textContent = this.runner.busy ? 'Running…' : 'Run';
    this.showProgress(true);
    // The seed field and the preset menu follow the experiment when it changes
    // (a new run, a link), not on every play or pause: a preset picked but not
    // yet loaded, or a seed being typed, stays as the user left it.
    const seed = String(this.exp.config.seed);
    if (seed !== this.shownSeed && document.activeElement !== this.seed) {
      this.seed.value = seed;
      this.shownSeed = seed;
    }
    const preset = this.exp.config.preset;
    if (preset !== this.shownPreset) {
      if (preset && this.exp.presetNames().includes(preset)) this.preset.value = preset;
      this.shownPreset = preset;
    }
  }

  /** The pending "Run"'s progress and time left (at most about 5 times a second). */
  showProgress(now = false) {
    const p = this.runner.progress;
    this.progressRow.hidden = p === null;
    if (p === null) return;
    const t = performance.now();
    if (!now && t - (this.shownAt ?? 0) < 200) return;
    this.shownAt = t;
    this.bar.max = p.total;
    this.bar.value = p.done;
    const pct = Math.floor((100 * p.done) / p.total);
    this.barText.textContent = `${int(p.done)} of ${int(p.total)} steps (${pct} %) · ${p.eta === null ? 'estimating the time left…' : `about ${duration(p.eta)} left`}`;
  }
}

/** "3 s", "1 min 20 s". */
function duration(ms) {
  const s = Math.max(1, Math.round(ms / 1000));
  return s < 60 ? `${s} s` : `${Math.floor(s / 60)} min ${s % 60} s`;
}
