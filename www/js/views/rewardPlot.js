// External reward per step over time (nested, and flat when compared), with
// the optimum for the rules in force as a dashed line. x = primitive steps.
import { el } from '../dom.js';
import { ResponsivePlot, pngButton, axes } from './plotTools.js';

export class RewardPlot {
  constructor(root, { experiment, curves }) {
    this.exp = experiment;
    this.curves = curves;
    const box = el('div', { id: 'reward-uplot' });
    this.plot = new ResponsivePlot(box, 230);
    root.append(el('div', { class: 'plot-tools' }, pngButton(() => this.plot.canvas, 'reward-per-step')), box);
    this.shown = -1;
  }

  render() {
    const { exp, curves } = this;
    const key = `${curves.version}/${exp.optimum}/${exp.compareFlat}`;
    if (key === this.shown) return;
    this.shown = key;
    const [x, nested, flat] = curves.data();
    const opt = x.map(() => exp.optimum ?? null);
    const data = [x, nested, flat, opt];
    if (!this.plot.plot || this.flatShown !== exp.compareFlat) {
      this.flatShown = exp.compareFlat;
      this.plot.create({
        scales: { x: { time: false } },
        axes: axes('steps', 'reward / step'),
        legend: { live: true },
        series: [
          { label: 'steps' },
          { label: exp.isNested() ? 'nested' : 'flat (learner)', stroke: '#2f6fd6', width: 2, value: (u, v) => v?.toFixed(3) ?? '–' },
          { label: 'flat (compare)', stroke: '#c0392b', width: 2, show: exp.compareFlat, value: (u, v) => v?.toFixed(3) ?? '–' },
          { label: 'optimum', stroke: '#555', width: 1, dash: [6, 4], value: (u, v) => v?.toFixed(3) ?? '–' },
        ],
      }, data);
    } else {
      this.plot.plot.setData(data);
    }
  }
}
