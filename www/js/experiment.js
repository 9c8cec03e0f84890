// The experiment the page is running: the configuration as a JS object and
// the engine's opaque handle. Live edits go through the handle's setters;
// anything the handle cannot change live (grid size, learner kind, seed)
// builds a new run. Listeners hear 'rebuild' (new handle) and 'config'
// (same handle, edited configuration); the URL hash follows both.
import * as nq from '../pkg/nestedq.js';

export const DEFAULT_PRESET = 'eq16';

export class Experiment extends EventTarget {
  constructor() {
    super();
    this.handle = null;
    this.config = null;
    this.compareFlat = false;
  }

  /** A fresh run of `config` (a JS object); throws the engine's error. */
  load(config) {
    this.adopt(new nq.Playground(JSON.stringify(config)));
  }

  loadPreset(name) {
    this.load(JSON.parse(nq.presetJson(name)));
  }

  /** Opens a share link; throws the engine's message if it is bad. */
  loadLink(hash) {
    this.adopt(nq.Playground.fromLink(hash));
  }

  loadSnapshot(text) {
    this.adopt(nq.Playground.fromSnapshot(text));
  }

  adopt(handle) {
    const old = this.handle;
    this.handle = handle;
    this.config = JSON.parse(handle.configJson());
    this.compareFlat = handle.flatSteps() !== undefined;
    if (old) old.free();
    if (this.wantFlat && !this.compareFlat && handle.isNested()) this.setCompareFlat(true);
    this.updateHash();
    this.dispatchEvent(new Event('rebuild'));
  }

  /** Same experiment, from step 0 (a new handle). */
  restart() {
    this.load(this.config);
  }

  /** The live setters: `what` is 'rules', 'world' or 'learner'. */
  setRules(rules) {
    this.handle.setRules(JSON.stringify(rules));
    this.edited();
  }

  setWorld(world) {
    this.handle.setWorld(JSON.stringify(world));
    this.edited();
  }

  setLearner(learner) {
    this.handle.setLearner(JSON.stringify(learner));
    this.edited();
  }

  setCompareFlat(on) {
    this.wantFlat = on;
    if (!this.handle.isNested()) on = false;
    this.handle.setCompareFlat(on);
    this.compareFlat = on;
    this.dispatchEvent(new Event('flat'));
  }

  /** The rules in force (those of the current phase). */
  get rules() {
    return this.config.phases[this.handle.worldView().phase].rules;
  }

  edited() {
    this.config = JSON.parse(this.handle.configJson());
    this.updateHash();
    this.dispatchEvent(new Event('config'));
  }

  link() {
    return this.handle.link();
  }

  /** The page's address with the experiment in its hash. */
  url() {
    return location.href.split('#')[0] + '#' + this.link();
  }

  updateHash() {
    const hash = '#' + this.link();
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }
}
