// Line plots of chosen skills' performance over time (Figs. 5–6), from the
// same buckets as the heatmap; the cursor shows each value and the time.
// Which choices are plotted comes from the shared picker; at first the
// world's key skills (its panel finders and the positions of its panels).
import { el } from '../dom.js';
import { ResponsivePlot, pngButton, axes, SERIES_COLOURS } from './plotTools.js';
import { ChoicePicker } from './choicePicker.js';
import { keySkills, label } from './worldText.js';

export class SkillPlot {
  constructor(root, { experiment }) {
    this.exp = experiment;
    this.picker = new ChoicePicker({
      id: 'skill-picks',
      title: 'Plotted',
      defaults: (choices, world) => keySkills(world, choices),
      onChange: () => this.render(),
    });
    const box = el('div', { id: 'skill-uplot' });
    this.plot = new ResponsivePlot(box, 220);
    root.append(el('div', { class: 'plot-tools' }, pngButton(() => this.plot.canvas, 'skill-performance')), this.picker.root, box);
  }

  render() {
    const exp = this.exp;
    const choices = exp.choices();
    this.picker.update(choices, exp.config.world);
    const perf = exp.performance();
    const n = choices.length;
    const buckets = perf.length / n;
    const w = exp.performanceWidth();
    const ids = this.picker.ids;
    const x = Array.from({ length: buckets }, (_, i) => (i + 0.5) * w);
    const ys = ids.map((u) => Array.from(perf.subarray(u * buckets, (u + 1) * buckets), (v) => (Number.isFinite(v) ? v : null)));
    const data = [x, ...ys];
    const key = `${n}:${ids.join(',')}`;
    if (!this.plot.plot || this.key !== key) {
      this.key = key;
      this.plot.create({
        scales: { x: { time: false } },
        axes: axes('steps', 'performance'),
        series: [{ label: 'steps' }, ...ids.map((u, k) => ({
          label: label(choices[u]),
          stroke: SERIES_COLOURS[k % SERIES_COLOURS.length],
          width: 2,
          spanGaps: true,
          value: (_, v) => v?.toFixed(2) ?? '–',
        }))],
      }, data);
    } else this.plot.plot.setData(data);
  }
}
