// Seeds: external reward per step over time, the median over the finished
// seeds with its interquartile band, and the optimum of the rules then in
// force as a dashed line (or a word saying there is none).
import { el } from '../dom.js';
import { band } from '../seeds/bands.js';
import { BandPlot } from './seedBandPlot.js';
import { rowsToDraw } from '../seeds/results.js';

/** The optimum at each x: that of the rules in force there (the first greedy point at or after it). */
export function optimumAt(xs, greedy) {
  return xs.map((x) => greedy.find((g) => g.step >= x)?.optimum ?? null);
}

export class SeedReward {
  constructor(root, { seeds }) {
    this.seeds = seeds;
    this.note = el('p', { class: 'hint', id: 'seeds-reward-note' });
    this.plot = new BandPlot(root, { id: 'seeds-reward-plot', name: 'seeds-reward-per-step', yLabel: 'reward / step', reference: 'optimum' });
    root.append(this.note);
    this.shown = null;
  }

  render() {
    const r = this.seeds.results;
    const rows = rowsToDraw(this, r);
    if (rows === null) return;
    if (rows.length === 0) {
      this.plot.clear();
      this.note.textContent = 'No finished seed yet.';
      return;
    }
    const b = band(rows.map((row) => row.reward));
    const opt = optimumAt(b.x, rows[0].greedy);
    const known = opt.some((v) => v !== null);
    this.plot.draw(b, known ? opt : null);
    this.note.textContent = `Median and interquartile band over ${rows.length} seed${rows.length === 1 ? '' : 's'}, each point the mean over its stretch of steps. `
      + (known ? 'Dashed: the optimum of the rules in force.' : 'No optimum: this world is too large for the engine to solve, so none is drawn.');
  }
}
