// Shared bits of the plot views: a uPlot that follows its container's
// width, and "PNG" buttons that save a canvas (uPlot draws on one too).
import uPlot from '../../vendor/uPlot.esm.js';
import { el, download } from '../dom.js';

/** A uPlot in `root`, resized with it; `make()` returns fresh options. */
export class ResponsivePlot {
  constructor(root, height) {
    this.root = root;
    this.height = height;
    this.plot = null;
    new ResizeObserver(() => this.plot?.setSize({ width: this.width(), height: this.height })).observe(root);
  }

  width() {
    return Math.max(240, this.root.clientWidth || 460);
  }

  create(opts, data) {
    this.plot?.destroy();
    this.plot = new uPlot({ ...opts, width: this.width(), height: this.height }, data, this.root);
    return this.plot;
  }

  get canvas() {
    return this.plot?.ctx.canvas;
  }
}

/** A button that downloads `getCanvas()` as `name`.png. */
export function pngButton(getCanvas, name, title) {
  const b = el('button', { class: 'small', text: 'PNG', title: title ?? `Download this plot as ${name}.png.` });
  b.addEventListener('click', () => {
    const c = getCanvas();
    if (c) c.toBlob((blob) => blob && download(blob, `${name}.png`), 'image/png');
  });
  return b;
}

export const SERIES_COLOURS = ['#2f6fd6', '#2e9e4f', '#e07a00', '#8e44ad', '#c0392b', '#16a085', '#7f8c8d', '#d35400', '#2c3e50', '#b7950b'];

/** Axis options with legible fonts and a label. */
export function axes(xLabel, yLabel) {
  const font = '12px system-ui, sans-serif';
  return [
    { label: xLabel, font, labelFont: font, values: (u, ticks) => ticks.map(fmtSteps) },
    { label: yLabel, font, labelFont: font, size: 55 },
  ];
}

export function fmtSteps(x) {
  if (x === null || x === undefined) return '';
  if (Math.abs(x) >= 1e6) return `${+(x / 1e6).toFixed(2)}M`;
  if (Math.abs(x) >= 1e3) return `${+(x / 1e3).toFixed(1)}k`;
  return String(Math.round(x));
}
