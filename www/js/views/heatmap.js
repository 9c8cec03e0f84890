// Skill performance as a heatmap, choice × time (Figs. 5–6 for every choice
// at once): each cell is the mean performance r_LOW of a choice's
// invocations that ended in that time bucket; blank where it was not used.
// The rows are the choices picked in the shared picker (all at first), a
// line between groups. With many rows (a 16 × 16 world has 267 choices) the
// position skills' rows get thinner, down to 3 px, so that the map stays
// about one screen high, and are labelled as a group ("positions",
// "Q11–Q266"); the other groups keep a named row each.
import { el, fmt, int } from '../dom.js';
import { viridis } from './colours.js';
import { pngButton } from './plotTools.js';
import { ChoicePicker } from './choicePicker.js';
import { groupRanges, groups, label, nameSpan } from './worldText.js';

const ROW = 11; // CSS pixels per choice, when they fit
const MIN_ROW = 3; // the thinnest position row
const TALL = 720; // CSS pixels the rows shrink to fit in
const LABEL = 42; // width of the name column
const WIDE_LABEL = 56; // ... when thin rows carry a group's name ("positions")

/** Each picked choice's row: its top and height in CSS pixels. */
export function rowLayout(picked) {
  const positions = picked.filter((c) => c.group === 'position').length;
  const thin = picked.length * ROW > TALL && positions > 0
    ? Math.max(MIN_ROW, Math.min(ROW, Math.floor((TALL - (picked.length - positions) * ROW) / positions)))
    : ROW;
  let top = 0;
  return picked.map((c) => {
    const h = c.group === 'position' ? thin : ROW;
    const row = { top, h };
    top += h;
    return row;
  });
}

export class Heatmap {
  constructor(root, { experiment }) {
    this.exp = experiment;
    this.picker = new ChoicePicker({
      id: 'heatmap-picks',
      title: 'Rows',
      defaults: (choices) => choices.map((c) => c.id),
      onChange: () => this.render(),
    });
    this.canvas = el('canvas', { id: 'heatmap-canvas' });
    this.tip = el('div', { class: 'tooltip', id: 'heatmap-tip', text: 'Hover over (or tap) the map for a choice\'s performance at a time.' });
    this.scale = el('canvas', { width: 140, height: 10 });
    this.lo = el('span');
    this.hi = el('span');
    root.append(
      el('div', { class: 'plot-tools' },
        el('span', { class: 'legend-scale' }, this.lo, this.scale, this.hi),
        pngButton(() => this.canvas, 'skill-performance-heatmap')),
      this.picker.root,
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
    const choices = exp.choices();
    this.choices = choices;
    this.picker.update(choices, exp.config.world);
    const rows = this.picker.ids;
    this.rows = rows;
    const picked = rows.map((u) => choices[u]);
    this.canvas.title = `Rows: ${rows.length === choices.length ? `every choice (${groupRanges(choices)})` : `${rows.length} of the ${choices.length} choices`}; columns: time. Hover for the value.`;
    this.canvas.dataset.rows = rows.join(',');
    const data = exp.performance();
    const n = choices.length;
    const buckets = data.length / n;
    this.data = data;
    this.buckets = buckets;
    this.width = exp.performanceWidth();
    // The scale spans the finite values of the rows shown, the lowest 2%
    // clipped so one bad early invocation does not wash out the rest.
    const finite = rows.flatMap((u) => Array.from(data.subarray(u * buckets, (u + 1) * buckets))).filter(Number.isFinite).sort((a, b) => a - b);
    const lo = finite.length ? finite[Math.floor(finite.length * 0.02)] : -1;
    const hi = finite.length ? finite[finite.length - 1] : 0;
    this.range = [lo, hi > lo ? hi : lo + 1];
    this.lo.textContent = fmt(this.range[0], 1);
    this.hi.textContent = fmt(this.range[1], 1);
    const cssW = Math.max(300, this.canvas.parentElement.clientWidth || 460);
    const layout = rowLayout(picked);
    this.layout = layout;
    this.canvas.dataset.rowTops = layout.map((r) => r.top).join(',');
    const cssH = Math.max(1, layout.length ? layout[layout.length - 1].top + layout[layout.length - 1].h : 0);
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(cssW * dpr);
    this.canvas.height = Math.round(cssH * dpr);
    this.canvas.style.height = `${cssH}px`;
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, cssW, cssH);
    const labelW = layout.some((r) => r.h < ROW) ? WIDE_LABEL : LABEL;
    this.labelW = labelW;
    const plotW = cssW - labelW;
    this.plotW = plotW;
    this.cssW = cssW;
    if (rows.length === 0 || buckets === 0) return;
    const img = ctx.createImageData(buckets, rows.length);
    const [a, b] = this.range;
    rows.forEach((u, j) => {
      for (let i = 0; i < buckets; i++) {
        const v = data[u * buckets + i];
        const k = 4 * (j * buckets + i);
        if (Number.isFinite(v)) {
          const [r, g, bl] = viridis((v - a) / (b - a));
          img.data.set([r, g, bl, 255], k);
        } else img.data.set([240, 238, 232, 255], k);
      }
    });
    // Scale the bucket image up without smoothing: one block per bucket.
    const off = new OffscreenCanvas(buckets, rows.length);
    off.getContext('2d').putImageData(img, 0, 0);
    ctx.imageSmoothingEnabled = false;
    layout.forEach(({ top, h }, j) => ctx.drawImage(off, 0, j, buckets, 1, labelW, top, plotW, h));
    ctx.font = '10px ui-monospace, monospace';
    ctx.textBaseline = 'middle';
    ctx.fillStyle = '#1d2330';
    // A name for each full-height row; a group of thin rows is named once.
    // A line where one group of choices ends and the next begins.
    ctx.beginPath();
    let j = 0;
    for (const g of groups(picked)) {
      const { top, h } = layout[j];
      if (h === ROW) g.choices.forEach((c, k) => ctx.fillText(c.name, 2, top + k * ROW + ROW / 2));
      else {
        ctx.fillText(g.label, 2, top + ROW / 2);
        ctx.fillText(nameSpan(g.choices), 2, top + ROW + ROW / 2);
      }
      j += g.choices.length;
      if (j < picked.length) {
        ctx.moveTo(labelW, layout[j].top);
        ctx.lineTo(cssW, layout[j].top);
      }
    }
    ctx.strokeStyle = '#1d2330';
    ctx.stroke();
  }

  hover(ev) {
    if (!this.data || !this.rows?.length || !this.buckets) return;
    const r = this.canvas.getBoundingClientRect();
    const x = ((ev.clientX - r.left) / r.width) * this.cssW - this.labelW;
    const y = ((ev.clientY - r.top) / r.height) * this.canvas.clientHeight;
    const j = this.layout.findIndex((row) => y >= row.top && y < row.top + row.h);
    if (x < 0 || j < 0 || j >= this.rows.length) return;
    const u = this.rows[j];
    const i = Math.min(this.buckets - 1, Math.floor((x / this.plotW) * this.buckets));
    const v = this.data[u * this.buckets + i];
    const from = i * this.width;
    this.tip.textContent = `${label(this.choices[u])} · steps ${int(from)}–${int(from + this.width)} · ${Number.isFinite(v) ? `performance ${fmt(v, 2)}` : 'not used'}`;
  }
}
