// Skill performance as a heatmap, choice × time (Figs. 5–6 for all 26
// choices at once): each cell is the mean performance r_LOW of a choice's
// invocations that ended in that time bucket; blank where it was not used.
import { el, fmt, int } from '../dom.js';
import { viridis } from './colours.js';
import { pngButton } from './plotTools.js';

const ROW = 11; // CSS pixels per choice
const LABEL = 42; // width of the name column

export class Heatmap {
  constructor(root, { experiment }) {
    this.exp = experiment;
    this.canvas = el('canvas', { id: 'heatmap-canvas', title: 'Rows: choices Q0–Q25; columns: time. Hover (or tap) for the value.' });
    this.tip = el('div', { class: 'tooltip', id: 'heatmap-tip', text: 'Hover over (or tap) the map for a choice\'s performance at a time.' });
    this.scale = el('canvas', { width: 140, height: 10 });
    this.lo = el('span');
    this.hi = el('span');
    root.append(
      el('div', { class: 'plot-tools' },
        el('span', { class: 'legend-scale' }, this.lo, this.scale, this.hi),
        pngButton(() => this.canvas, 'skill-performance-heatmap')),
      el('div', { class: 'heatmap-wrap' }, this.canvas), this.tip);
    // Pointer events: a mouse shows values as it moves, a finger where it taps
    // (a touch "leaves" as it lifts, so only a mouse clears the value).
    this.canvas.addEventListener('pointermove', (ev) => this.hover(ev));
    this.canvas.addEventListener('pointerdown', (ev) => this.hover(ev));
    this.canvas.addEventListener('pointerleave', (ev) => { if (ev.pointerType === 'mouse') this.tip.textContent = ' '; });
    const sctx = this.scale.getContext('2d');
    for (let i = 0; i < 140; i++) {
      const [r, g, b] = viridis(i / 139);
      sctx.fillStyle = `rgb(${r},${g},${b})`;
      sctx.fillRect(i, 0, 1, 10);
    }
  }

  render() {
    const exp = this.exp;
    this.choices ??= exp.choices();
    const data = exp.performance();
    const n = this.choices.length;
    const buckets = data.length / n;
    this.data = data;
    this.buckets = buckets;
    this.width = exp.performanceWidth();
    // The scale spans the finite values, the lowest 2% clipped so one bad
    // early invocation does not wash out the rest.
    const finite = Array.from(data).filter(Number.isFinite).sort((a, b) => a - b);
    const lo = finite.length ? finite[Math.floor(finite.length * 0.02)] : -1;
    const hi = finite.length ? finite[finite.length - 1] : 0;
    this.range = [lo, hi > lo ? hi : lo + 1];
    this.lo.textContent = fmt(this.range[0], 1);
    this.hi.textContent = fmt(this.range[1], 1);
    const cssW = Math.max(300, this.canvas.parentElement.clientWidth || 460);
    const cssH = n * ROW;
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(cssW * dpr);
    this.canvas.height = Math.round(cssH * dpr);
    this.canvas.style.height = `${cssH}px`;
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, cssW, cssH);
    const plotW = cssW - LABEL;
    this.plotW = plotW;
    this.cssW = cssW;
    const img = ctx.createImageData(Math.max(1, buckets), n);
    const [a, b] = this.range;
    for (let u = 0; u < n; u++) {
      for (let i = 0; i < buckets; i++) {
        const v = data[u * buckets + i];
        const k = 4 * (u * buckets + i);
        if (Number.isFinite(v)) {
          const [r, g, bl] = viridis((v - a) / (b - a));
          img.data.set([r, g, bl, 255], k);
        } else img.data.set([240, 238, 232, 255], k);
      }
    }
    // Scale the bucket image up without smoothing: one block per bucket.
    const off = new OffscreenCanvas(Math.max(1, buckets), n);
    off.getContext('2d').putImageData(img, 0, 0);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(off, LABEL, 0, plotW, cssH);
    ctx.font = '10px ui-monospace, monospace';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#1d2330';
    for (let u = 0; u < n; u++) ctx.fillText(this.choices[u].name, 2, u * ROW + ROW / 2);
    ctx.strokeStyle = '#1d2330';
    ctx.beginPath();
    ctx.moveTo(LABEL, 5 * ROW);
    ctx.lineTo(cssW, 5 * ROW);
    ctx.stroke();
  }

  hover(ev) {
    if (!this.data) return;
    const r = this.canvas.getBoundingClientRect();
    const x = ((ev.clientX - r.left) / r.width) * this.cssW - LABEL;
    const u = Math.floor((ev.clientY - r.top) / ROW);
    if (x < 0 || u < 0 || u >= this.choices.length) return;
    const i = Math.min(this.buckets - 1, Math.floor((x / this.plotW) * this.buckets));
    const v = this.data[u * this.buckets + i];
    const c = this.choices[u];
    const from = i * this.width;
    this.tip.textContent = `${c.name} ${c.description} · steps ${int(from)}–${int(from + this.width)} · ${Number.isFinite(v) ? `performance ${fmt(v, 2)}` : 'not used'}`;
  }
}
