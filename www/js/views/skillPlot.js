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
    const plot = this.plot.plot;
    if (plot && this.n === n && extends_(ids, this.ids)) {
      // Picks added after the plotted ones (or the last ones dropped) change
      // the plot series by series; anything else draws it anew, so a colour
      // always follows its series' place. Ticking boxes one by one at 8 × 8
      // rebuilt a plot of up to 75 series per tick.
      for (let k = this.ids.length; k < ids.length; k++) plot.addSeries(this.series(choices, ids[k], k));
      for (let k = this.ids.length; k > ids.length; k--) plot.delSeries(k);
      this.ids = ids.slice();
      plot.setData(data);
      return;
    }
    this.n = n;
    this.ids = ids.slice();
    this.plot.create({
      scales: { x: { time: false } },
      axes: axes('steps', 'performance'),
      series: [{ label: 'steps' }, ...ids.map((u, k) => this.series(choices, u, k))],
    }, data);
  }

  /** The options of the `k`-th plotted series, choice `u`. */
  series(choices, u, k) {
    return {
      label: label(choices[u]),
      stroke: SERIES_COLOURS[k % SERIES_COLOURS.length],
      width: 2,
      spanGaps: true,
      value: (_, v) => v?.toFixed(2) ?? '–',
    };
  }
}

/** Whether one of `a` and `b` starts with the other. */
function extends_(a, b) {
  const k = Math.min(a.length, b.length);
  for (let i = 0; i < k; i++) if (a[i] !== b[i]) return false;
  return true;
}
