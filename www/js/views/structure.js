// The emergent structure (Figs. 8–10): which choices each skill's greedy
// policy invokes over a greedy rollout, layered by call depth, edges
// weighted by use. SVG built with createElementNS; click a skill to select it.
import { el, svg, fmt } from '../dom.js';

const ROLLOUT = 2000; // greedy steps per structure graph
const W = 540;
const LAYER = 74;
const BOX = [44, 22];

const FEATURE_CLASS = { 6: 'feature-blue', 9: 'feature-blue', 7: 'feature-green', 10: 'feature-green' };

export class Structure {
  constructor(root, { experiment, onSelect }) {
    this.exp = experiment;
    this.onSelect = onSelect;
    this.selected = 9;
    this.box = el('div', { class: 'structure', id: 'structure-graph' });
    this.note = el('p', { class: 'hint', id: 'structure-note' });
    root.append(this.box, this.note);
  }

  select(skill) {
    this.selected = skill;
    for (const n of this.box.querySelectorAll('.node')) n.classList.toggle('selected', Number(n.dataset.choice) === skill);
  }

  render() {
    const exp = this.exp;
    if (!exp.isNested()) {
      this.box.replaceChildren();
      this.note.textContent = 'The flat learner has no hierarchy: it chooses among the five primitives only.';
      return;
    }
    this.choices ??= exp.choices();
    const s = exp.structure(ROLLOUT);
    const layers = [[null]];
    s.depth.forEach((d, u) => {
      if (d === null) return;
      (layers[d] ??= []).push(u);
    });
    for (let d = 0; d < layers.length; d++) layers[d] ??= [];
    const pos = new Map();
    layers.forEach((nodes, d) => {
      nodes.sort((a, b) => (a ?? -1) - (b ?? -1));
      nodes.forEach((u, j) => pos.set(u, [((j + 1) * W) / (nodes.length + 1), 24 + d * LAYER]));
    });
    const H = 24 + (layers.length - 1) * LAYER + 30;
    const g = svg('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', 'aria-label': 'Structure graph: who invokes whom' });
    const max = Math.max(1, ...s.edges.map((e) => e.count));
    for (const e of s.edges) {
      const a = pos.get(e.parent);
      const b = pos.get(e.child);
      if (!a || !b) continue;
      const [x0, y0] = [a[0], a[1] + BOX[1] / 2];
      const [x1, y1] = [b[0], b[1] - BOX[1] / 2];
      const my = (y0 + y1) / 2;
      const path = svg('path', {
        class: 'edge',
        d: `M${x0},${y0} C${x0},${my} ${x1},${my} ${x1},${y1}`,
        'stroke-width': (0.8 + 5 * Math.log1p(e.count) / Math.log1p(max)).toFixed(2),
        'stroke-opacity': (0.35 + 0.6 * e.count / max).toFixed(2),
      });
      path.append(svg('title', { text: `${e.parent === null ? 'top level' : this.choices[e.parent].name} → ${this.choices[e.child].name}: ${e.count} calls` }));
      g.append(path);
    }
    for (const [u, [x, y]] of pos) {
      const top = u === null;
      const c = top ? null : this.choices[u];
      const cls = ['node', top ? 'top' : c.primitive ? 'primitive' : 'skill', FEATURE_CLASS[u] ?? '', u === this.selected ? 'selected' : ''].join(' ');
      const node = svg('g', { class: cls, 'data-choice': top ? '' : u, transform: `translate(${x},${y})` },
        svg('rect', { x: -BOX[0] / 2, y: -BOX[1] / 2, width: BOX[0], height: BOX[1], rx: 4 }),
        svg('text', { text: top ? 'top' : c.name }),
        svg('title', { text: top ? 'The top level: chooses by B (bottom-up control)' : `${c.name} ${c.description}${c.primitive ? '' : ' — click for its trace and policy'}` }));
      if (!top && !c.primitive) node.addEventListener('click', () => { this.select(u); this.onSelect(u); });
      g.append(node);
    }
    layers.forEach((_, d) => g.append(svg('text', { class: 'layer-label', x: 2, y: 28 + d * LAYER, text: d === 0 ? '' : `depth ${d}` })));
    this.box.replaceChildren(g);
    this.note.textContent = `Greedy rollout of ${s.steps} steps (learning frozen, no exploration): reward per step ${fmt(s.reward_per_step, 3)}.`;
  }
}
