// Bottom-up responses B^u(x) for every choice u in one state (Fig. 7): the
// animat's current state, or one the user picks, as a bar chart (SVG).
import { el, svg, select, fmt } from '../dom.js';

const LIGHTS = [['0', 'none'], ['1', 'blue'], ['2', 'green']];
const LIGHT_INDEX = { none: 0, blue: 1, green: 2 };

export class BottomUp {
  constructor(root, { experiment }) {
    this.exp = experiment;
    this.follow = el('input', { id: 'bu-follow', type: 'checkbox', checked: true, title: 'Show the state the animat is in now.' });
    this.light = select(LIGHTS, '1', { id: 'bu-light', title: 'The signal light of the state.' });
    this.conf = el('select', { id: 'bu-configuration', title: 'The configuration (which decides the floor under the cell).' });
    this.cell = el('input', { id: 'bu-cell', type: 'number', min: 0, step: 1, class: 'short', value: 10, title: 'The cell (position) of the state.' });
    const atStart = el('button', { class: 'small', text: 'start state', title: 'The start cell under the first light, where the top level chooses most (where Fig. 7 is judged).' });
    this.chart = el('div', { id: 'bu-chart' });
    this.note = el('p', { class: 'hint', id: 'bu-note' });
    root.append(
      el('div', { class: 'row' }, this.follow, el('label', { for: 'bu-follow', text: 'current state' }),
        el('label', { for: 'bu-light', text: 'light' }), this.light,
        el('label', { for: 'bu-configuration', text: 'in' }), this.conf,
        el('label', { for: 'bu-cell', text: 'cell' }), this.cell, atStart),
      this.chart, this.note);
    const pick = () => { this.follow.checked = false; this.render(); };
    for (const c of [this.light, this.conf, this.cell]) c.addEventListener('change', pick);
    this.follow.addEventListener('change', () => this.render());
    atStart.addEventListener('click', () => {
      const w = this.exp.config.world;
      this.cell.value = w.start;
      this.light.value = String(LIGHT_INDEX[w.lights[0]]);
      this.conf.value = String(w.initial_configuration);
      pick();
    });
  }

  render() {
    const exp = this.exp;
    const names = exp.config.world.configurations.map((c) => c.name);
    if (this.conf.options.length !== names.length || [...this.conf.options].some((o, i) => o.textContent !== names[i])) {
      const v = this.conf.value;
      this.conf.replaceChildren(...names.map((n, i) => el('option', { value: i, text: n })));
      this.conf.value = v && Number(v) < names.length ? v : '0';
    }
    if (!exp.isNested()) {
      this.chart.replaceChildren();
      this.note.textContent = 'Bottom-up responses belong to the nested learner; this run is flat.';
      return;
    }
    if (this.follow.checked) {
      const v = exp.worldView();
      this.light.value = String(LIGHT_INDEX[v.light]);
      this.conf.value = String(v.configuration);
      this.cell.value = v.position;
    }
    this.cell.max = exp.config.world.width * exp.config.world.height - 1;
    const args = [Number(this.light.value), Number(this.conf.value), Number(this.cell.value)];
    const b = exp.bottomUp(...args);
    const avail = exp.available(...args);
    this.choices ??= exp.choices();
    this.draw(b, avail);
    let best = -1;
    for (let u = 0; u < b.length; u++) if (avail[u] && (best < 0 || b[u] > b[best])) best = u;
    this.note.textContent = best < 0 ? '' : `Largest response the top level may choose here: ${this.choices[best].name} ${this.choices[best].description} (B = ${fmt(b[best], 2)}).`;
  }

  draw(b, avail) {
    const W = 520;
    const H = 200;
    const left = 34;
    const bottom = 28;
    const top = 8;
    const n = b.length;
    const lo = Math.min(-1, ...b);
    const hi = Math.max(1, ...b);
    const y = (v) => top + ((hi - v) / (hi - lo)) * (H - top - bottom);
    const bw = (W - left) / n;
    const g = svg('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': 'Bottom-up response of every choice in this state' });
    for (const t of [lo, 0, hi]) {
      g.append(svg('line', { x1: left, x2: W, y1: y(t), y2: y(t), stroke: t === 0 ? '#1d2330' : '#e1ded4' }),
        svg('text', { x: left - 4, y: y(t) + 4, 'text-anchor': 'end', 'font-size': 10, fill: '#5c6475', text: fmt(t, 1) }));
    }
    for (let u = 0; u < n; u++) {
      const v = b[u];
      const x = left + u * bw;
      const colour = !avail[u] ? '#c9c5b8' : u === 9 ? '#2f6fd6' : u === 10 ? '#2e9e4f' : u < 5 ? '#8a8678' : '#e07a00';
      const rect = svg('rect', { x: x + 1, width: Math.max(1, bw - 2), y: Math.min(y(v), y(0)), height: Math.max(0.5, Math.abs(y(v) - y(0))), fill: colour });
      rect.append(svg('title', { text: `${this.choices[u].name} ${this.choices[u].description}: B = ${fmt(v, 3)}${avail[u] ? '' : ' (not available here)'}` }));
      g.append(rect, svg('text', { x: x + bw / 2, y: H - bottom + 12, 'text-anchor': 'middle', 'font-size': 8.5, fill: '#1d2330', text: String(u) }));
    }
    g.append(svg('text', { x: left + (W - left) / 2, y: H - 3, 'text-anchor': 'middle', 'font-size': 10, fill: '#5c6475', text: 'choice u (Q0–Q4 primitives, Q5–Q25 skills)' }));
    this.chart.replaceChildren(g);
  }
}
