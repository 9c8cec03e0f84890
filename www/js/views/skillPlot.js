// Line plots of chosen skills' performance over time (Figs. 5–6), from the
// same buckets as the heatmap; the cursor shows each value and the time.
import { el } from '../dom.js';
import { ResponsivePlot, pngButton, axes, SERIES_COLOURS } from './plotTools.js';

const DEFAULT = [9, 10, 11, 25]; // the paper's Figs. 5–6

export class SkillPlot {
  constructor(root, { experiment }) {
    this.exp = experiment;
    this.selected = new Set(DEFAULT);
    this.picks = el('div', { class: 'skill-picks', id: 'skill-picks', title: 'Choose which choices to plot.' });
    const box = el('div', { id: 'skill-uplot' });
    this.plot = new ResponsivePlot(box, 220);
    root.append(el('div', { class: 'plot-tools' }, pngButton(() => this.plot.canvas, 'skill-performance')), this.picks, box);
  }

  pickers(choices) {
    this.picks.replaceChildren(...choices.map((c) => {
      const box = el('input', { type: 'checkbox', checked: this.selected.has(c.id), 'data-choice': c.id });
      box.addEventListener('change', () => {
        if (box.checked) this.selected.add(c.id);
        else this.selected.delete(c.id);
        this.plot.plot?.destroy();
        this.plot.plot = null;
        this.render();
      });
      return el('label', { title: c.description }, box, c.name);
    }));
  }

  render() {
    const exp = this.exp;
    if (!this.choices) {
      this.choices = exp.choices();
      this.pickers(this.choices);
    }
    const perf = exp.performance();
    const n = this.choices.length;
    const buckets = perf.length / n;
    const w = exp.performanceWidth();
    const ids = [...this.selected].sort((a, b) => a - b);
    const x = Array.from({ length: buckets }, (_, i) => (i + 0.5) * w);
    const ys = ids.map((u) => Array.from(perf.subarray(u * buckets, (u + 1) * buckets), (v) => (Number.isFinite(v) ? v : null)));
    const data = [x, ...ys];
    const key = ids.join(',');
    if (!this.plot.plot || this.key !== key) {
      this.key = key;
      this.plot.create({
        scales: { x: { time: false } },
        axes: axes('steps', 'performance'),
        series: [{ label: 'steps' }, ...ids.map((u, k) => ({
          label: `${this.choices[u].name} ${this.choices[u].description}`,
          stroke: SERIES_COLOURS[k % SERIES_COLOURS.length],
          width: 2,
          spanGaps: true,
          value: (_, v) => v?.toFixed(2) ?? '–',
        }))],
      }, data);
    } else this.plot.plot.setData(data);
  }
}
