// The finished seeds of one Seeds run: what was run (the configuration and
// link at the start, the seeds, the choices), every seed's row or failure,
// and whether the experiment has been edited since (stale). The views read
// this; only the panel changes it.

/** The configuration apart from its seed, as a key: a seed opened from the table is still this run's experiment. */
export function experimentKey(config) {
  return JSON.stringify({ ...config, seed: 0 });
}

/** Runs started in this page, so two runs' results never share a stamp. */
let runs = 0;

/**
 * The rows `view` should draw, or null when it has drawn them already: it
 * keeps the stamp (`results.stamp` and `extra`, a choice of its own) it
 * last drew in `view.shown`.
 */
export function rowsToDraw(view, results, extra = '') {
  const key = results ? `${results.stamp}/${extra}` : null;
  if (key === view.shown) return null;
  view.shown = key;
  return results?.rows ?? [];
}

export class SeedResults {
  constructor({ config, link, seeds, choices }) {
    this.config = config;
    this.link = link;
    this.seeds = seeds;
    this.choices = choices;
    this.key = experimentKey(config);
    /** Finished rows by seed: { seed, line, record (the parsed line), shapes, reward, greedy, performance }. */
    this.bySeed = new Map();
    /** Failed seeds: seed -> message. */
    this.failed = new Map();
    this.stale = false;
    this.version = 0;
    this.run = ++runs;
  }

  /** Changes whenever the rows do, and from one run to the next. */
  get stamp() {
    return `${this.run}.${this.version}`;
  }

  add(row) {
    this.bySeed.set(row.seed, { ...row, record: JSON.parse(row.line) });
    this.version++;
  }

  fail(seed, message) {
    this.failed.set(seed, message);
    this.version++;
  }

  /** The finished rows, by seed. */
  get rows() {
    return [...this.bySeed.values()].sort((a, b) => a.seed - b.seed);
  }

  /** Whether `config` is another experiment than the one run (its seed aside). */
  differsFrom(config) {
    return experimentKey(config) !== this.key;
  }
}
