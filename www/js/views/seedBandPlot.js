// The Seeds views' one plot: a median over seeds with its interquartile
// band (uPlot bands between the upper and lower quartile series), and
// optionally a dashed reference line (the optimum). Not a view: a part the
// seed views embed.
import { el } from '../dom.js';
import { ResponsivePlot, pngButton, axes } from './plotTools.js';

const FILL = 'rgba(47, 111, 214, 0.18)';

export class BandPlot {
  /** `id` of the plot's box, `name` for its PNG, axis labels, `reference` the dashed line's label (or null). */
  constructor(root, { id, name, xLabel = 'steps', yLabel, reference = null, height = 210 }) {
    this.box = el('div', { id });
    this.plot = new ResponsivePlot(this.box, height);
    this.axes = axes(xLabel, yLabel);
    this.reference = reference;
    root.append(el('div', { class: 'plot-tools' }, pngButton(() => this.plot.canvas, name)), this.box);
  }

  /** Draws `b` ({ x, q1, median, q3 } from bands.js) and `ref` (one value per x, or null). */
  draw(b, ref = null) {
    const fmt = (u, v) => (v === null || v === undefined ? '–' : v.toFixed(3));
    const series = [
      { label: 'steps' },
      { label: 'upper quartile', stroke: 'rgba(47, 111, 214, 0.5)', width: 1, value: fmt },
      { label: 'median', stroke: '#2f6fd6', width: 2, value: fmt },
      { label: 'lower quartile', stroke: 'rgba(47, 111, 214, 0.5)', width: 1, value: fmt },
    ];
    const data = [b.x, b.q3, b.median, b.q1];
    if (ref) {
      series.push({ label: this.reference, stroke: '#555', width: 1, dash: [6, 4], value: fmt });
      data.push(ref);
    }
    this.plot.create({
      scales: { x: { time: false } },
      axes: this.axes,
      legend: { live: true },
      series,
      bands: [{ series: [1, 3], fill: FILL }],
    }, data);
  }

  clear() {
    this.plot.plot?.destroy();
    this.plot.plot = null;
  }
}
