// The experiment the page is running: the configuration as a JS object and
// the engine's opaque handle, and the only page module that holds the handle
// or imports the engine (besides main.js's init). Every change to the run
// and every read of it goes through a method here. Live edits go through
// the handle's setters; what the handle cannot change live (grid size,
// learner kind, seed) builds a new run. Listeners hear:
//   'rebuild'  a new run (new handle: loaded, restarted, resized, new kind);
//   'config'   the configuration was edited live (same handle);
//   'reset'    the learner or the world was reset (same configuration);
//   'flat'     the flat comparison was switched on or off;
//   'placed'   the animat was put somewhere (cell, configuration, light);
//   'panic'    the engine panicked: `panicked` holds its message, and every
//              later call throws EnginePanic (the instance is unusable).
// The URL hash follows 'rebuild' and 'config'.
import * as nq from '../pkg/nestedq.js';

export const DEFAULT_PRESET = 'eq16';

/** Thrown by every call into the engine once it has panicked; its message is the panic's. */
export class EnginePanic extends Error {
  constructor(message) {
    super(message);
    this.name = 'EnginePanic';
  }
}

/** The parts of the configuration `edit` changes. */
const SECTIONS = ['rules', 'world', 'learner'];

/** The address's mark that "compare with flat" is on (outside the engine's link). */
export const FLAT_PARAM = '&flat=1';

export class Experiment extends EventTarget {
  constructor() {
    super();
    /** The engine's handle: page code uses the methods below; public for the browser tests and the benchmark. */
    this.handle = null;
    this.config = null;
    this.compareFlat = false;
    /** The panic's message once the engine has panicked, else null. */
    this.panicked = null;
    /** The page's own parameters after the link in the hash ('&seeds=8'): outside the configuration, kept across runs. */
    this.hashSuffix = '';
  }

  // ---- Every call into the engine ---------------------------------------

  /**
   * Runs `call` (a call into the engine). A panic (the engine's hook kept its
   * message) or any other trap (a WebAssembly.RuntimeError) leaves the
   * instance unusable: the experiment keeps the message, emits 'panic' once
   * and throws EnginePanic, now and at every later call. Other errors (the
   * engine refusing bad input, naming the field) pass through unchanged.
   */
  engine(call) {
    if (this.panicked !== null) throw new EnginePanic(this.panicked);
    try {
      return call();
    } catch (e) {
      const message = lastPanic() ?? (e instanceof WebAssembly.RuntimeError ? `the engine trapped: ${e.message}` : null);
      if (message === null) throw e;
      this.panicked = message;
      this.emit('panic');
      throw new EnginePanic(message);
    }
  }

  /** `handle` with every method call going through engine(). */
  guarded(handle) {
    return new Proxy(handle, {
      get: (target, key) => {
        const v = Reflect.get(target, key);
        return typeof v === 'function' ? (...args) => this.engine(() => v.apply(target, args)) : v;
      },
    });
  }

  // ---- New runs -------------------------------------------------------

  /** A fresh run of `config` (a JS object); throws the engine's error. */
  load(config) {
    this.adopt(this.engine(() => new nq.Playground(JSON.stringify(config))));
  }

  loadPreset(name) {
    this.load(this.presetConfig(name));
  }

  /** Opens a share link; throws the engine's message if it is bad. */
  loadLink(hash) {
    const handle = this.engine(() => nq.Playground.fromLink(hash));
    /** The tag of the engine that made the link opened last (null: an untagged, older link). */
    this.linkEngine = this.engine(() => nq.linkEngine(hash)) ?? null;
    this.adopt(handle);
  }

  loadSnapshot(text) {
    this.adopt(this.engine(() => nq.Playground.fromSnapshot(text)));
  }

  adopt(handle) {
    const old = this.handle;
    this.handle = this.guarded(handle);
    this.config = JSON.parse(this.handle.configJson());
    this.compareFlat = this.handle.flatSteps() !== undefined;
    if (old) old.free();
    if (this.wantFlat && !this.compareFlat && this.handle.isNested()) this.setCompareFlat(true);
    this.updateHash();
    this.emit('rebuild');
  }

  /** Same experiment, from step 0 (a new handle). */
  restart() {
    this.load(this.config);
  }

  // ---- Changes to the running experiment -------------------------------

  /**
   * Edits one `section` of the configuration ('rules' — those in force —,
   * 'world' or 'learner'): `change` gets a copy to modify. Applied live, or
   * as a new run when the grid size or the learner kind changed (a new size
   * moves the start, rule positions and panels into the grid, `fitToGrid`).
   * Returns what fitting the grid changed, in words ([] for any other edit).
   * Throws the engine's error, leaving the run as it was.
   */
  edit(section, change) {
    if (!SECTIONS.includes(section)) throw new Error(`edit: unknown section "${section}" (one of ${SECTIONS.join(', ')})`);
    const part = structuredClone(section === 'rules' ? this.rules : this.config[section]);
    change(part);
    const now = this.config[section];
    const resized = section === 'world' && (part.width !== now.width || part.height !== now.height);
    if (resized || (section === 'learner' && part.kind !== now.kind)) {
      const config = structuredClone(this.config);
      config[section] = part;
      const fitted = resized ? fitToGrid(config, now) : [];
      this.load(config);
      return fitted;
    }
    const json = JSON.stringify(part);
    if (section === 'rules') this.handle.setRules(json);
    else if (section === 'world') this.handle.setWorld(json);
    else this.handle.setLearner(json);
    this.config = JSON.parse(this.handle.configJson());
    this.updateHash();
    this.emit('config');
    return [];
  }

  /** Puts the animat at `cell` under configuration `configuration` and the `lightIndex`-th light. */
  place(cell, configuration, lightIndex) {
    this.handle.place(cell, configuration, lightIndex);
    this.emit('placed');
  }

  /** Forgets everything learned (tables, statistics, step 0, first phase); the world goes on. */
  resetLearner() {
    this.handle.resetLearner();
    this.emit('reset');
  }

  /** The animat back to the start, initial configuration and first light, world RNG reseeded. */
  resetWorld() {
    this.handle.resetWorld();
    this.emit('reset');
  }

  /** Runs a flat learner beside the nested one (from step 0), or stops it; kept across new runs. */
  setCompareFlat(on) {
    this.wantFlat = on;
    if (!this.handle.isNested()) on = false;
    this.handle.setCompareFlat(on);
    this.compareFlat = on;
    this.updateHash();
    this.emit('flat');
  }

  /** `n` more primitive steps (the flat twin, if on, catches up). */
  run(n) {
    this.handle.run(n);
  }

  emit(type) {
    if (type !== 'placed') this.optimumCache = null;
    this.dispatchEvent(new Event(type));
  }

  // ---- Reads of the run, for the views ---------------------------------

  /** The rules in force (those of the current phase). */
  get rules() {
    return this.config.phases[this.handle.worldView().phase].rules;
  }

  /** The best reward per step under the rules in force (undefined: too big to solve); recomputed after every event but 'placed'. */
  get optimum() {
    this.optimumCache ??= { value: this.handle.optimumRewardPerStep() };
    return this.optimumCache.value;
  }

  /** The grid, the animat, its recent path, the light, the phase and the live call stack. */
  worldView() { return this.handle.worldView(); }
  steps() { return this.handle.steps(); }
  rewardSum() { return this.handle.rewardSum(); }
  /** The flat twin's steps and reward sum (undefined when not compared). */
  flatSteps() { return this.handle.flatSteps(); }
  flatRewardSum() { return this.handle.flatRewardSum(); }
  isNested() { return this.handle.isNested(); }
  /** Every choice (primitives, then skills): id, name, description, primitive. */
  choices() { return this.handle.choices(); }
  /** Mean performance per choice and time bucket, choice-major (Figs. 5–6). */
  performance() { return this.handle.performance(); }
  performanceWidth() { return this.handle.performanceWidth(); }
  /** B^u for every choice u in state (light, configuration, cell) (Fig. 7). */
  bottomUp(light, configuration, cell) { return this.handle.bottomUp(light, configuration, cell); }
  /** Which choices the top level may take in that state (1/0 per choice). */
  available(light, configuration, cell) { return this.handle.available(light, configuration, cell); }
  /** Who invokes whom over a greedy rollout of `steps` steps (Figs. 8–10). */
  structure(steps) { return this.handle.structure(steps); }
  /** A skill's greedy trace from a start state (Tables 1–4). */
  trace(skill, configuration, start, lightIndex) { return this.handle.trace(skill, configuration, start, lightIndex); }
  defaultTraceLight(skill) { return this.handle.defaultTraceLight(skill); }
  /** A skill's greedy choice in every cell under one light and configuration. */
  policy(skill, light, configuration) { return this.handle.policy(skill, light, configuration); }
  greedyRewardPerStep(steps) { return this.handle.greedyRewardPerStep(steps); }
  /** The free cells reachable from the start (where the animat may be put), ascending. */
  freeCells() { return [...this.handle.freeCells()]; }
  /** The named learner setting running ('paper-literal', 'recommended'), or undefined when the fields match neither. */
  setting() { return this.handle.setting(); }
  /** γ in this world: learner.gamma, or what "diameter" makes of it here. */
  gamma() { return this.handle.gamma(); }
  /** The value learner.initial_q starts every Q at in this world (the tables take it at the next reset). */
  initialQ() { return this.handle.initialQ(); }
  /** The value learner.initial_q_position_moves starts the position skills' moves at (initialQ() when null). */
  initialQPositionMoves() { return this.handle.initialQPositionMoves(); }
  /** Crystallisation: { threshold, skills: [{ choice, name, scale, crystallised, reopened }], log: [{ step, choice, name, kind }] }, or null when off. */
  crystal() { return this.handle.crystal(); }
  /** The whole run as JSON, re-opened exactly by loadSnapshot. */
  snapshot() { return this.handle.snapshot(); }
  /** A digest of the whole simulation: equal runs have equal checksums. */
  checksum() { return this.handle.checksum(); }
  /** The share link (configuration and seed) without the '#'. */
  link() { return this.handle.link(); }

  /** The page's own address (origin and path, wherever it is served) with the experiment in its hash. */
  url() {
    return location.origin + location.pathname + this.hash();
  }

  /**
   * '#' + the engine's link, then the page's own parameters, which the engine
   * ignores (everything from the first '&'): `&flat=1` while "compare with
   * flat" is on, and the Seeds panel's `hashSuffix`.
   */
  hash() {
    return '#' + this.link() + (this.compareFlat ? FLAT_PARAM : '') + this.hashSuffix;
  }

  updateHash() {
    const hash = this.hash();
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }

  // ---- The engine's facts, not tied to this run -------------------------

  /** The seeds the Seeds panel runs for this experiment, `n` of them from its seed; throws naming seeds, seed or phases. */
  pageSeeds(n) { return [...this.engine(() => nq.pageSeeds(this.link(), n))]; }
  /** The trace-shape table over seeds of the rows' `shapes`: [[trace, [{ sequence, reached, paper, seeds }]]]. */
  shapeTable(shapes) { return this.engine(() => nq.shapeTable(JSON.stringify(shapes))); }

  presetNames() { return this.engine(() => nq.presetNames()); }
  /** A preset's whole configuration as a JS object. */
  presetConfig(name) { return JSON.parse(this.engine(() => nq.presetJson(name))); }
  /** A seed from the browser's entropy. */
  freshSeed() { return this.engine(() => nq.freshSeed()); }
  /** The named learner settings: [{ name, about, ...fields }], every learner field each one sets (Setting::fields). */
  learnerSettings() { return this.engine(() => nq.learnerSettings()); }
  /** The engine's bounds (max_side, max_seed, …). */
  limits() { return this.engine(() => nq.limits()); }
  /** This engine's version: { crate, commit, tag } (the tag is what links carry). */
  engineVersion() { return this.engine(() => nq.engineVersion()); }
}

/** The panic hook's message, if the engine panicked (null if it did not, or cannot say). */
function lastPanic() {
  try {
    return nq.lastPanic() ?? null;
  } catch {
    return null;
  }
}

/**
 * Fits `config` (resized from `old` columns × rows) to its grid: the start
 * and rule positions outside it move to the last cell, walls outside it or on
 * the start go, and a panel outside it moves to the cell nearest the one at
 * its row and column, clamped into the new grid, that holds no wall and no
 * other panel of its configuration (dropped only when there is none). Returns
 * what it changed, in words, for the editor to say (a valid size only: else
 * the engine names the field).
 */
function fitToGrid(config, old) {
  const w = config.world;
  const cells = w.width * w.height;
  const changes = [];
  if (!Number.isInteger(cells) || cells <= 0) return changes;
  if (w.start >= cells) {
    changes.push(`the start moved from cell ${w.start} to ${cells - 1}`);
    w.start = cells - 1;
  }
  if (w.walls) {
    const gone = w.walls.filter((c) => c >= cells || c === w.start);
    if (gone.length) changes.push(`wall${gone.length > 1 ? 's' : ''} ${gone.join(', ')} removed`);
    w.walls = w.walls.filter((c) => !gone.includes(c));
  }
  const walls = new Set(w.walls ?? []);
  const at = (c) => [Math.floor(c / w.width), c % w.width];
  for (const conf of w.configurations) {
    const kept = [];
    const outside = [];
    for (const p of conf.panels) (p.cell < cells && !walls.has(p.cell) ? kept : outside).push(p);
    for (const p of outside) {
      const taken = new Set(kept.map((k) => k.cell));
      const row = Math.min(Math.floor(p.cell / old.width), w.height - 1);
      const col = Math.min(p.cell % old.width, w.width - 1);
      let best = null;
      for (let c = 0; c < cells; c++) {
        if (walls.has(c) || taken.has(c)) continue;
        const [r, k] = at(c);
        const d = Math.abs(r - row) + Math.abs(k - col);
        if (best === null || d < best.d) best = { c, d };
      }
      if (best === null) {
        changes.push(`${conf.name}'s ${p.colour} panel at cell ${p.cell} removed (no free cell)`);
        continue;
      }
      changes.push(`${conf.name}'s ${p.colour} panel moved from cell ${p.cell} to ${best.c}`);
      kept.push({ ...p, cell: best.c });
    }
    conf.panels = kept;
  }
  for (const phase of config.phases) {
    for (const r of phase.rules.rules) {
      if (r.position !== null && r.position >= cells) {
        changes.push(`a rule's position ${r.position} became ${cells - 1}`);
        r.position = cells - 1;
      }
    }
  }
  return changes;
}
