// The Seeds panel: runs the experiment the page holds (exactly its link:
// every phase at its length) over N seeds s, s+1, …, s+N−1 (s the
// experiment's seed) in Web Workers (./pool.js), by default max(1, cores − 1)
// of them at once so the main view stays smooth. Progress per seed and
// overall with the time left, Cancel, stale marking when the experiment is
// edited, the offer to run when a link carries `&seeds=N`, and the exports.
// The views over the results (views/seed*.js) read `results` and are
// re-rendered from here. Not a view: it owns the workers.
import { el, int, download } from '../dom.js';
import { SeedPool } from './pool.js';
import { SeedResults } from './results.js';
import { csv, jsonLines } from './exportRows.js';
import { seedsParam, seedsSuffix } from './linkParam.js';

export const DEFAULT_SEEDS = 8;
const MAX_SEEDS = 64;
/** The seed views refresh at most this often while seeds finish. */
const RENDER_MS = 1500;
/** The progress display refreshes at most this often while seeds run. */
const PROGRESS_MS = 250;

/** Workers by default: every core but one for the main view, at most N. */
export function defaultWorkers(n, cores = navigator.hardwareConcurrency || 2) {
  return Math.max(1, Math.min(n, cores - 1));
}

/** A time still to go, rounded up: "3 s", "2 min". */
function seconds(s) {
  if (s === null || !Number.isFinite(s)) return '…';
  return s < 90 ? `${Math.ceil(s)} s` : `${Math.ceil(s / 60)} min`;
}

/** A time taken, as measured: "2.1 s", "42 s", "3 min 5 s". */
function took(s) {
  if (s < 10) return `${s.toFixed(1)} s`;
  return s < 90 ? `${Math.round(s)} s` : `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
}

export class SeedsPanel {
  /**
   * `report` runs a user's action showing its error, `reportRender` a render
   * (which leaves a standing error alone; `report` when not given); `engine`:
   * the page's compiled engine module, for the workers; `views` (set later)
   * are re-rendered on every change.
   */
  constructor(root, { experiment, report, reportRender = report, engine }) {
    this.exp = experiment;
    this.engine = engine;
    this.report = report;
    this.reportRender = reportRender;
    this.root = root;
    this.views = [];
    this.results = null;
    this.pool = null;
    const cores = navigator.hardwareConcurrency || 2;
    this.n = el('input', { id: 'seeds-n', type: 'number', min: 1, max: MAX_SEEDS, step: 1, value: DEFAULT_SEEDS, title: `Seeds to run, 1–${MAX_SEEDS}: the experiment's seed s and the next N − 1.` });
    this.workers = el('input', { id: 'seeds-workers', type: 'number', min: 1, max: MAX_SEEDS, step: 1, value: Math.max(1, cores - 1), title: `Workers running at once (this machine has ${cores} cores; one is left for the main view by default).` });
    this.runButton = el('button', { id: 'seeds-run', text: 'Run seeds', onclick: () => this.run() });
    this.cancelButton = el('button', { id: 'seeds-cancel', text: 'Cancel', disabled: true, onclick: () => this.cancel() });
    this.error = el('p', { id: 'seeds-error', class: 'seeds-error', role: 'alert', hidden: true });
    this.offer = el('p', { id: 'seeds-offer', class: 'seeds-offer', hidden: true });
    this.stale = el('p', { id: 'seeds-stale', class: 'seeds-stale', hidden: true },
      el('span', { text: 'These results are of the experiment as it was before your last edit, not of the one now in the main view. ' }),
      el('button', { id: 'seeds-rerun', class: 'small', text: 'Re-run on this experiment', onclick: () => this.run() }));
    this.bar = el('progress', { id: 'seeds-progress', max: 1, value: 0, hidden: true });
    this.status = el('span', { id: 'seeds-status', 'aria-live': 'polite' });
    this.list = el('ol', { id: 'seeds-list', class: 'seeds-list' });
    this.csvButton = el('button', { id: 'seeds-csv', class: 'small', text: 'CSV', disabled: true, title: 'The per-seed table as CSV.', onclick: () => this.export('csv') });
    this.jsonButton = el('button', { id: 'seeds-jsonl', class: 'small', text: 'JSON lines', disabled: true, title: 'One line per seed, the record `nestedq sweep` writes: `nestedq merge` reads it.', onclick: () => this.export('jsonl') });
    root.append(
      el('div', { class: 'row' },
        el('label', { for: 'seeds-n', text: 'Seeds N' }), this.n,
        el('label', { for: 'seeds-workers', text: 'workers' }), this.workers,
        this.runButton, this.cancelButton),
      el('p', { class: 'hint', id: 'seeds-range' }),
      this.offer, this.error, this.stale,
      el('div', { class: 'row' }, this.bar, this.status),
      this.list,
      el('div', { class: 'row' }, el('span', { class: 'hint', text: 'Export the table:' }), this.csvButton, this.jsonButton));
    this.range = root.querySelector('#seeds-range');
    this.n.addEventListener('input', () => this.describe());
    for (const ev of ['rebuild', 'config']) experiment.addEventListener(ev, () => { this.checkStale(); this.describe(); });
    // N from the address: read before main.js opens the hash (and on every
    // new hash, before it does), so the hash it writes keeps `&seeds=N`.
    this.fromHash();
    window.addEventListener('hashchange', () => this.fromHash());
  }

  /** The failing-worker test hook: `?fail-seed=K` makes seed K's worker fail, where the engine has its test hooks. */
  get failSeed() {
    const v = new URLSearchParams(location.search).get('fail-seed');
    return v === null ? null : Number(v);
  }

  /** The seed of the main view (for the table's highlight), when it is one of the results' experiment. */
  get currentSeed() {
    return this.results && !this.results.stale ? this.exp.config?.seed : null;
  }

  fromHash() {
    const raw = seedsParam(location.hash);
    this.offer.hidden = true;
    if (raw === null) {
      this.exp.hashSuffix = '';
      return;
    }
    const n = Number(raw);
    if (!Number.isInteger(n) || n < 1 || n > MAX_SEEDS) {
      this.exp.hashSuffix = '';
      this.showError(`The link's seeds: must be an integer in [1, ${MAX_SEEDS}], got "${raw.slice(0, 20)}"; the experiment opened without it.`);
      return;
    }
    this.exp.hashSuffix = seedsSuffix(n);
    this.n.value = n;
    this.offer.replaceChildren(
      el('span', { text: `This link asks for its experiment over ${n} seed${n === 1 ? '' : 's'}. ` }),
      el('button', { id: 'seeds-offer-run', class: 'small', text: `Run ${n} seed${n === 1 ? '' : 's'}`, onclick: () => this.run() }));
    this.offer.hidden = false;
  }

  /** Says which seeds N would run. */
  describe() {
    const n = Number(this.n.value);
    const s = this.exp.config?.seed;
    if (s === undefined) return;
    this.range.textContent = Number.isInteger(n) && n >= 1 && n <= MAX_SEEDS
      ? `Seeds ${s}–${s + n - 1}, every phase at its length (${int(this.exp.config.phases.reduce((a, p) => a + p.steps, 0))} steps each): the same runs as nestedq sweep --link … --first-seed ${s} --seeds ${n}.`
      : `N must be an integer in [1, ${MAX_SEEDS}].`;
  }

  showError(text) {
    this.error.textContent = text;
    this.error.hidden = false;
  }

  run() {
    this.error.hidden = true;
    this.offer.hidden = true;
    const n = Number(this.n.value);
    let seeds;
    try {
      seeds = this.exp.pageSeeds(n);
    } catch (e) {
      this.showError(e.message ?? String(e));
      return;
    }
    const workers = Math.round(Number(this.workers.value));
    if (!Number.isInteger(workers) || workers < 1 || workers > MAX_SEEDS) {
      this.showError(`workers: must be an integer in [1, ${MAX_SEEDS}], got ${this.workers.value}`);
      return;
    }
    this.pool?.cancel();
    const link = this.exp.link();
    this.results = new SeedResults({ config: structuredClone(this.exp.config), link, seeds, choices: this.exp.choices() });
    this.exp.hashSuffix = seedsSuffix(n);
    this.exp.updateHash();
    const pool = new SeedPool({ link, seeds, workers, module: this.engine, failSeed: this.failSeed });
    this.pool = pool;
    pool.addEventListener('progress', () => this.progressSoon());
    pool.addEventListener('row', (e) => { this.results.add(e.detail.row); this.progressSoon(); this.renderSoon(); });
    pool.addEventListener('failed', (e) => { this.results.fail(e.detail.seed, e.detail.error); this.progressSoon(); this.renderSoon(); });
    pool.addEventListener('done', () => this.finished());
    this.runButton.disabled = true;
    this.cancelButton.disabled = false;
    this.bar.hidden = false;
    this.stale.hidden = true;
    (this.root.closest('.card') ?? this.root).classList.remove('stale');
    this.list.replaceChildren(...pool.states.map((s) => el('li', { 'data-progress-seed': s.seed })));
    pool.start();
    this.progress();
    this.renderNow();
  }

  cancel() {
    const pool = this.pool;
    if (!pool || pool.cancelled || pool.finished) return;
    pool.cancel();
    this.runButton.disabled = false;
    this.cancelButton.disabled = true;
    const done = pool.states.filter((s) => s.status === 'done').length;
    this.progress();
    this.status.textContent = `Cancelled: ${done} of ${pool.states.length} seeds had finished.`;
    this.renderNow();
  }

  finished() {
    const pool = this.pool;
    this.runButton.disabled = false;
    this.cancelButton.disabled = true;
    const failed = pool.states.filter((s) => s.status === 'failed').length;
    const secs = (performance.now() - pool.started) / 1000;
    this.progress();
    this.status.textContent = `${pool.states.length - failed} of ${pool.states.length} seeds finished in ${took(secs)}${failed ? `; ${failed} failed (see the table)` : ''}.`;
    this.renderNow();
  }

  /** Shows the progress within PROGRESS_MS: workers report many times a second, the display need not. */
  progressSoon() {
    this.progressTimer ??= setTimeout(() => { this.progressTimer = null; this.progress(); }, PROGRESS_MS);
  }

  progress() {
    clearTimeout(this.progressTimer);
    this.progressTimer = null;
    const pool = this.pool;
    const { done, total, left } = pool.progress();
    this.bar.value = total ? done / total : 0;
    const finished = pool.states.filter((s) => s.status === 'done' || s.status === 'failed').length;
    this.status.textContent = `${finished} of ${pool.states.length} seeds, ${total ? `${int(done)} of ${int(total)} steps` : 'starting'}; about ${seconds(left)} left`;
    pool.states.forEach((s, i) => {
      const li = this.list.children[i];
      if (!li) return;
      const pct = s.total ? Math.floor((100 * s.steps) / s.total) : 0;
      li.dataset.status = s.status;
      li.textContent = `seed ${s.seed}: ${s.status === 'running' ? `${pct}%` : s.status}`;
    });
    const rows = this.results.rows.length > 0;
    this.csvButton.disabled = !rows;
    this.jsonButton.disabled = !rows;
  }

  checkStale() {
    if (!this.results || !this.exp.config) return;
    const stale = this.results.differsFrom(this.exp.config);
    if (stale !== this.results.stale) {
      this.results.stale = stale;
      this.results.version++;
    }
    this.stale.hidden = !stale;
    (this.root.closest('.card') ?? this.root).classList.toggle('stale', stale);
    this.renderNow();
  }

  /** Opens seed `seed` of the results' experiment in the main view (step 0). */
  open(seed) {
    const config = structuredClone(this.results.config);
    config.seed = seed;
    this.report(() => this.exp.load(config));
  }

  export(kind) {
    const rows = this.results?.rows ?? [];
    if (rows.length === 0) return;
    const s = this.results.seeds;
    const name = `seeds-${s[0]}-${s[s.length - 1]}`;
    if (kind === 'csv') download(new Blob([csv(rows)], { type: 'text/csv' }), `${name}.csv`);
    else download(new Blob([jsonLines(rows)], { type: 'application/x-ndjson' }), `${name}.jsonl`);
  }

  renderSoon() {
    if (this.timer) return;
    this.timer = setTimeout(() => { this.timer = null; this.renderNow(); }, RENDER_MS);
  }

  renderNow() {
    for (const v of this.views) this.reportRender(() => v.render());
  }
}
