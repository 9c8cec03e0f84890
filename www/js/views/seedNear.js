// Seeds: the share of the finished seeds whose greedy policy (learning
// frozen) is near the optimum reward per step, over time.
import { el } from '../dom.js';
import { nearOptimum } from '../seeds/bands.js';
import { ResponsivePlot, pngButton, axes } from './plotTools.js';
import { rowsToDraw } from '../seeds/results.js';

/** What near means, in words (the engine's optimum::near_optimal decides). */
const NEAR = 'near the optimum (within 0.05 of it, or 80 % of the way from −1 where that is stricter)';

export class SeedNear {
  constructor(root, { seeds }) {
    this.seeds = seeds;
    const box = el('div', { id: 'seeds-near-plot' });
    this.plot = new ResponsivePlot(box, 180);
    this.note = el('p', { class: 'hint', id: 'seeds-near-note' });
    root.append(el('div', { class: 'plot-tools' }, pngButton(() => this.plot.canvas, 'seeds-near-optimum')), box, this.note);
    this.shown = null;
  }

  render() {
    const r = this.seeds.results;
    const rows = rowsToDraw(this, r);
    if (rows === null) return;
    const { x, share } = nearOptimum(rows);
    if (rows.length === 0 || share.every((s) => s === null)) {
      this.plot.plot?.destroy();
      this.plot.plot = null;
      this.note.textContent = rows.length === 0 ? 'No finished seed yet.' : 'No optimum: this world is too large for the engine to solve, so nearness to it cannot be measured.';
      return;
    }
    this.plot.create({
      scales: { x: { time: false }, y: { range: [0, 1] } },
      axes: axes('steps', 'share of seeds'),
      series: [{ label: 'steps' }, { label: 'near the optimum', stroke: '#2e9e4f', width: 2, value: (u, v) => (v === null ? '–' : `${Math.round(v * 100)}%`) }],
    }, [x, share]);
    const last = share.at(-1);
    this.note.textContent = `At the end, ${Math.round(last * rows.length)} of ${rows.length} greedy policies are ${NEAR} (greedy rollouts of 1,000 steps along the way, 10,000 at the end).`;
  }
}
