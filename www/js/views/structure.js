// The emergent structure (Figs. 8–10): which choices each skill's greedy
// policy invokes over a greedy rollout, layered by call depth, edges
// weighted by use. Only the choices the rollout uses are drawn (a control
// shows the others too). Each layer's boxes wrap into rows that fit the
// width, the position skills placed by their cells' columns, one row per
// grid row that has any; so no two boxes overlap, whatever the grid.
// Selecting a skill highlights its edges. A crystallised skill (its
// exploration faded out, ./crystal.js) carries a small mark in its box's
// corner and says so in its tooltip. SVG built with createElementNS.
import { el, svg, fmt } from '../dom.js';
import { label, groups, nameSpan } from './worldText.js';

const ROLLOUT = 2000; // greedy steps per structure graph
const W = 560;
const LEFT = 54; // room for the layer labels
const BOX = [44, 22];
const SLOT = BOX[0] + 6; // horizontal pitch of the boxes
const ROW = BOX[1] + 8; // vertical pitch of the rows within a layer
const LAYER_GAP = 34; // between layers, where the edges run
const PER_ROW = Math.floor((W - LEFT - 4) / SLOT);

export class Structure {
  constructor(root, { experiment, onSelect }) {
    this.exp = experiment;
    this.onSelect = onSelect;
    this.selected = null;
    this.all = el('input', { id: 'structure-all', type: 'checkbox', title: 'Also draw the choices the greedy rollout does not use, in a section of their own.' });
    this.box = el('div', { class: 'structure', id: 'structure-graph' });
    this.note = el('p', { class: 'hint', id: 'structure-note' });
    root.append(el('div', { class: 'row' }, this.all, el('label', { for: 'structure-all', text: 'show unused choices too' })), this.box, this.note);
    this.all.addEventListener('change', () => this.render());
  }

  select(skill) {
    this.selected = skill;
    for (const n of this.box.querySelectorAll('[data-choice]')) n.classList.toggle('selected', Number(n.dataset.choice) === skill);
    const edges = [...this.box.querySelectorAll('.edge')];
    const on = edges.filter((e) => Number(e.dataset.parent) === skill || Number(e.dataset.child) === skill);
    for (const e of edges) e.classList.toggle('hl', on.includes(e));
    this.box.querySelector('svg')?.classList.toggle('has-selection', on.length > 0);
    // The highlighted edges on top of the others (still under the boxes).
    const layer = this.box.querySelector('.edges');
    if (layer) layer.append(...on);
  }

  render() {
    const exp = this.exp;
    const choices = exp.choices();
    this.choices = choices;
    if (!exp.isNested()) {
      this.box.replaceChildren();
      const prims = choices.filter((c) => c.primitive);
      this.note.textContent = `The flat learner has no hierarchy: it chooses among the ${prims.length} primitives (${nameSpan(prims)}) only.`;
      return;
    }
    const world = exp.config.world;
    const s = exp.structure(ROLLOUT);
    const layers = [];
    s.depth.forEach((d, u) => {
      if (d !== null) (layers[d - 1] ??= []).push(u);
    });
    for (let d = 0; d < layers.length; d++) layers[d] ??= [];
    const unused = s.depth.map((d, u) => (d === null ? u : -1)).filter((u) => u >= 0);
    const sections = layers.map((ids, d) => ({ title: `depth ${d + 1}`, ids }));
    if (this.all.checked && unused.length) sections.push({ title: 'not used', ids: unused, unused: true });

    const pos = new Map();
    pos.set(null, [LEFT + (W - LEFT) / 2, 6 + BOX[1] / 2]);
    let y = 6 + BOX[1] + LAYER_GAP;
    const labels = [];
    for (const sec of sections) {
      const rows = this.rows(sec.ids.map((u) => choices[u]), world);
      labels.push(svg('text', { class: 'layer-label', x: 2, y: y + BOX[1] / 2 + 4, text: sec.title }));
      for (const row of rows) {
        const x0 = LEFT + (W - LEFT - row.slots * SLOT) / 2 + SLOT / 2;
        for (const [slot, c] of row.items) pos.set(c.id, [x0 + slot * SLOT, y + BOX[1] / 2]);
        y += ROW;
      }
      y += LAYER_GAP - (ROW - BOX[1]);
    }
    const H = y - LAYER_GAP + 8;
    const g = svg('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': 'Structure graph: who invokes whom' });
    const edgeLayer = svg('g', { class: 'edges' });
    const max = Math.max(1, ...s.edges.map((e) => e.count));
    for (const e of s.edges) {
      const a = pos.get(e.parent);
      const b = pos.get(e.child);
      if (!a || !b) continue;
      const path = svg('path', {
        class: 'edge',
        'data-parent': e.parent ?? 'top',
        'data-child': e.child,
        d: curve(a, b),
        'stroke-width': (0.8 + 5 * Math.log1p(e.count) / Math.log1p(max)).toFixed(2),
        'stroke-opacity': (0.35 + 0.6 * e.count / max).toFixed(2),
      });
      path.append(svg('title', { text: `${e.parent === null ? 'top level' : choices[e.parent].name} → ${choices[e.child].name}: ${e.count} calls` }));
      edgeLayer.append(path);
    }
    g.append(edgeLayer);
    const [tx, ty] = pos.get(null);
    g.append(svg('g', { class: 'node top', 'data-top': '', transform: `translate(${tx},${ty})` },
      svg('rect', { x: -BOX[0] / 2, y: -BOX[1] / 2, width: BOX[0], height: BOX[1], rx: 4 }),
      svg('text', { text: 'top' }),
      svg('title', { text: 'The top level: chooses by B (bottom-up control)' })));
    const unusedSet = new Set(this.all.checked ? unused : []);
    const frozen = new Set((exp.crystal()?.skills ?? []).filter((k) => k.crystallised).map((k) => k.choice));
    for (const [u, [x, yy]] of pos) {
      if (u === null) continue;
      const c = choices[u];
      const colour = c.colour === 'blue' || c.colour === 'green' ? `feature-${c.colour}` : '';
      const cls = ['node', c.primitive ? 'primitive' : 'skill', colour, unusedSet.has(u) ? 'unused' : '', u === this.selected ? 'selected' : '', frozen.has(u) ? 'crystallised' : ''].filter(Boolean).join(' ');
      const clickable = !c.primitive;
      const node = svg('g', { class: cls, 'data-choice': u, 'data-crystallised': frozen.has(u) ? '' : undefined, transform: `translate(${x},${yy})`, tabindex: clickable ? 0 : undefined, role: clickable ? 'button' : undefined },
        svg('rect', { x: -BOX[0] / 2, y: -BOX[1] / 2, width: BOX[0], height: BOX[1], rx: 4 }),
        svg('text', { text: c.name }),
        frozen.has(u) ? svg('circle', { class: 'crystal-mark', cx: BOX[0] / 2 - 4, cy: -BOX[1] / 2 + 4, r: 2.5, fill: '#2f6fd6' }) : null,
        svg('title', { text: `${label(c)}${frozen.has(u) ? ' — crystallised: its exploration has faded out' : ''}${unusedSet.has(u) ? ' — not used in this rollout' : ''}${clickable ? ' — click for its trace and policy' : ''}` }));
      if (clickable) {
        const pick = () => { this.select(u); this.onSelect(u); };
        node.addEventListener('click', pick);
        node.addEventListener('keydown', (ev) => { if (ev.key === 'Enter' || ev.key === ' ') { ev.preventDefault(); pick(); } });
      }
      g.append(node);
    }
    g.append(...labels);
    this.box.replaceChildren(g);
    this.select(this.selected);
    const used = s.depth.filter((d) => d !== null).length;
    this.note.textContent = `Greedy rollout of ${s.steps} steps (learning frozen, no exploration): ${used} of the ${choices.length} choices used, reward per step ${fmt(s.reward_per_step, 3)}.`;
  }

  /**
   * The rows of one section: its choices in id order, wrapped at PER_ROW;
   * the position skills after the others, each in its cell's column and one
   * row per grid row holding any (top row first). Each row: { slots, items: [[slot, choice]] }.
   */
  rows(cs, world) {
    const rows = [];
    const flow = (list) => {
      for (let i = 0; i < list.length; i += PER_ROW) {
        const part = list.slice(i, i + PER_ROW);
        rows.push({ slots: part.length, items: part.map((c, k) => [k, c]) });
      }
    };
    for (const g of groups(cs)) {
      const placed = g.group === 'position' && world.width <= PER_ROW && g.choices.every((c) => Number.isInteger(c.cell));
      if (!placed) {
        flow(g.choices);
        continue;
      }
      for (let r = world.height - 1; r >= 0; r--) {
        const items = g.choices.filter((c) => Math.floor(c.cell / world.width) === r).map((c) => [c.cell % world.width, c]);
        if (items.length) rows.push({ slots: world.width, items });
      }
    }
    return this.merge(rows);
  }

  /** Puts short neighbouring flow rows (a few primitives, lights, floors) side by side where they fit. */
  merge(rows) {
    const out = [];
    for (const row of rows) {
      const last = out[out.length - 1];
      const flowing = (r) => r.items.every(([slot], k) => slot === k) && r.slots === r.items.length;
      if (last && flowing(last) && flowing(row) && last.slots + 1 + row.slots <= PER_ROW) {
        const shift = last.slots + 1;
        last.items.push(...row.items.map(([slot, c]) => [slot + shift, c]));
        last.slots += 1 + row.slots;
      } else out.push({ slots: row.slots, items: [...row.items] });
    }
    return out;
  }
}

/** An edge from box centre `a` to box centre `b`: downwards, upwards, or looping below when level. */
function curve([x0, y0], [x1, y1]) {
  const h = BOX[1] / 2;
  if (y1 > y0) {
    const [a, b] = [y0 + h, y1 - h];
    const m = (a + b) / 2;
    return `M${x0},${a} C${x0},${m} ${x1},${m} ${x1},${b}`;
  }
  if (y1 < y0) {
    const [a, b] = [y0 - h, y1 + h];
    const m = (a + b) / 2;
    return `M${x0},${a} C${x0},${m} ${x1},${m} ${x1},${b}`;
  }
  const dip = y0 + h + 16;
  return `M${x0},${y0 + h} C${x0},${dip} ${x1},${dip} ${x1},${y0 + h}`;
}
