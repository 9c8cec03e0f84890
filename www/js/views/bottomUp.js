// Bottom-up responses B^u(x) for the picked choices u in one state (Fig. 7):
// the animat's current state, or one the user picks, as a bar chart (SVG).
// Lights, cells and choices are read from the engine and the world.
import { el, svg, select, fmt, intField } from '../dom.js';
import { ChoicePicker } from './choicePicker.js';
import { groupRanges, lightNames, label } from './worldText.js';

const W = 520;
const H = 200;
const LEFT = 34;
const BOTTOM = 28;
const TOP = 8;
/** Narrowest bar that still carries its choice's name under it. */
const NAMED_BAR = 16;

export class BottomUp {
  constructor(root, { experiment, report }) {
    this.exp = experiment;
    this.picker = new ChoicePicker({
      id: 'bu-picks',
      title: 'Bars',
      defaults: (choices) => choices.map((c) => c.id),
      onChange: () => this.render(),
    });
    this.follow = el('input', { id: 'bu-follow', type: 'checkbox', checked: true, title: 'Show the state the animat is in now.' });
    this.light = el('select', { id: 'bu-light', title: 'The signal light of the state.' });
    this.conf = el('select', { id: 'bu-configuration', title: 'The configuration (which decides the floor under the cell).' });
    this.cell = el('input', { id: 'bu-cell', type: 'number', min: 0, step: 1, class: 'short', title: 'The cell (position) of the state.' });
    this.atStart = el('button', { class: 'small', text: 'start state', title: 'The start cell under the first light, where the top level chooses most (where Fig. 7 is judged).' });
    this.chart = el('div', { id: 'bu-chart' });
    this.note = el('p', { class: 'hint', id: 'bu-note' });
    root.append(
      el('div', { class: 'row' }, this.follow, el('label', { for: 'bu-follow', text: 'current state' }),
        el('label', { for: 'bu-light', text: 'light' }), this.light,
        el('label', { for: 'bu-configuration', text: 'in' }), this.conf,
        el('label', { for: 'bu-cell', text: 'cell' }), this.cell, this.atStart),
      this.picker.root, this.chart, this.note);
    const pick = () => { this.follow.checked = false; this.render(); };
    for (const c of [this.light, this.conf]) c.addEventListener('change', pick);
    // A cell outside the grid is answered on the page; the last cell shown stays.
    this.cell.addEventListener('change', () => report(() => {
      const w = this.exp.config.world;
      intField(this.cell, 'Bottom-up, cell', 0, w.width * w.height - 1, this.shown ?? w.start);
      pick();
    }));
    this.follow.addEventListener('change', () => this.render());
    this.atStart.addEventListener('click', () => {
      const w = this.exp.config.world;
      this.cell.value = w.start;
      this.light.value = String(this.lights.indexOf(w.lights[0]));
      this.conf.value = String(w.initial_configuration);
      pick();
    });
  }

  /** The selects and bounds follow the world and the engine's lights. */
  options(w, choices) {
    const names = w.configurations.map((c) => c.name);
    if (this.conf.options.length !== names.length || [...this.conf.options].some((o, i) => o.textContent !== names[i])) {
      const v = this.conf.value;
      this.conf.replaceChildren(...names.map((n, i) => el('option', { value: i, text: n })));
      this.conf.value = v && Number(v) < names.length ? v : '0';
    }
    const lights = lightNames(choices);
    if (lights.join() !== this.lights?.join()) {
      this.lights = lights;
      const v = this.light.value;
      this.light.replaceChildren(...select(lights.map((l, i) => [String(i), l]), '0').children);
      this.light.value = v && Number(v) < lights.length ? v : String(Math.max(0, lights.indexOf(w.lights[0])));
    }
    const cells = w.width * w.height;
    this.cell.max = cells - 1;
    if (this.cell.value === '' || Number(this.cell.value) >= cells) this.cell.value = w.start;
    this.atStart.title = `The start cell (${w.start}) under the first light (${w.lights[0]}), where the top level chooses most (where Fig. 7 is judged).`;
  }

  render() {
    const exp = this.exp;
    const w = exp.config.world;
    const choices = exp.choices();
    this.choices = choices;
    this.options(w, choices);
    this.picker.update(choices, w);
    if (!exp.isNested()) {
      this.chart.replaceChildren();
      this.note.textContent = 'Bottom-up responses belong to the nested learner; this run is flat.';
      return;
    }
    if (this.follow.checked) {
      const v = exp.worldView();
      this.light.value = String(this.lights.indexOf(v.light));
      this.conf.value = String(v.configuration);
      this.cell.value = v.position;
    }
    const args = [Number(this.light.value), Number(this.conf.value), Number(this.cell.value)];
    const b = exp.bottomUp(...args);
    this.shown = args[2];
    const avail = exp.available(...args);
    this.draw(b, avail, this.picker.ids);
    let best = -1;
    for (let u = 0; u < b.length; u++) if (avail[u] && (best < 0 || b[u] > b[best])) best = u;
    this.note.textContent = best < 0 ? '' : `Largest response the top level may choose here: ${label(choices[best])} (B = ${fmt(b[best], 2)}).`;
  }

  colour(c, available) {
    if (!available) return '#c9c5b8';
    if (c.primitive) return '#8a8678';
    if (c.colour === 'blue') return '#2f6fd6';
    if (c.colour === 'green') return '#2e9e4f';
    return '#e07a00';
  }

  draw(b, avail, ids) {
    const shown = ids.filter((u) => u < b.length);
    const values = shown.map((u) => b[u]);
    const lo = Math.min(-1, ...values);
    const hi = Math.max(1, ...values);
    const y = (v) => TOP + ((hi - v) / (hi - lo)) * (H - TOP - BOTTOM);
    const bw = (W - LEFT) / Math.max(1, shown.length);
    // Names under every bar when they fit, else under every k-th.
    const every = bw >= NAMED_BAR ? 1 : Math.ceil(NAMED_BAR / bw);
    const g = svg('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': 'Bottom-up response of the picked choices in this state' });
    for (const t of [lo, 0, hi]) {
      g.append(svg('line', { x1: LEFT, x2: W, y1: y(t), y2: y(t), stroke: t === 0 ? '#1d2330' : '#e1ded4' }),
        svg('text', { x: LEFT - 4, y: y(t) + 4, 'text-anchor': 'end', 'font-size': 10, fill: '#5c6475', text: fmt(t, 1) }));
    }
    shown.forEach((u, k) => {
      const c = this.choices[u];
      const v = b[u];
      const x = LEFT + k * bw;
      const rect = svg('rect', { x: x + Math.min(1, bw / 4), width: Math.max(1, bw - 2 * Math.min(1, bw / 4)), y: Math.min(y(v), y(0)), height: Math.max(0.5, Math.abs(y(v) - y(0))), fill: this.colour(c, avail[u]), 'data-bar': u });
      rect.append(svg('title', { text: `${label(c)}: B = ${fmt(v, 3)}${avail[u] ? '' : ' (not available here)'}` }));
      g.append(rect);
      if (k % every === 0) g.append(svg('text', { x: x + bw / 2, y: H - BOTTOM + 12, 'text-anchor': 'middle', 'font-size': 8.5, fill: '#1d2330', text: String(u) }));
    });
    const caption = shown.length === this.choices.length ? groupRanges(this.choices) : `${shown.length} of ${this.choices.length} choices`;
    g.append(svg('text', { x: LEFT + (W - LEFT) / 2, y: H - 3, 'text-anchor': 'middle', 'font-size': 10, fill: '#5c6475', text: `choice u (${caption})` }));
    this.chart.replaceChildren(g);
  }
}
