// One skill in detail: its greedy trace from a chosen start cell,
// configuration and light (Tables 1–4, in the paper's format), its route on
// the grid (Fig. 8b) and its greedy choice in every cell (arrows for
// primitives, names for sub-skills; walls drawn dark, without a choice). The skill comes from the shared picker
// (or a click in the structure graph); the first is the panel finder of the
// world's first light.
import { el, fmt, intField } from '../dom.js';
import { fit, drawFloors, drawPath, centre, cellSize, INK } from '../grid.js';
import { ChoicePicker } from './choicePicker.js';
import { floorSkill, lightNames, label } from './worldText.js';

/** Arrows for the primitives, by the engine's names for them. */
const ARROWS = { Up: '↑', Down: '↓', Left: '←', Right: '→', Stay: '·' };

/** The skill a newcomer looks at first: the one finding the first light's panel. */
export function firstSkill(choices, world) {
  const skill = floorSkill(choices, world.lights[0]) ?? choices.find((c) => !c.primitive);
  return skill?.id;
}

export class SkillDetail {
  constructor(root, { experiment, report }) {
    this.exp = experiment;
    this.picker = new ChoicePicker({
      id: 'detail-skill',
      title: 'Skill',
      multiple: false,
      offer: (c) => !c.primitive,
      defaults: (choices, world) => [firstSkill(choices, world)],
      onChange: () => this.show(this.picker.value),
    });
    this.conf = el('select', { id: 'detail-configuration', title: 'The configuration (World1, World2, …) to trace in.' });
    this.start = el('input', { id: 'detail-start', type: 'number', min: 0, step: 1, class: 'short', title: 'The cell the trace starts from.' });
    this.light = el('select', { id: 'detail-light', title: 'The light in force: a position in the light sequence.' });
    this.summary = el('p', { class: 'hint', id: 'trace-summary' });
    this.table = el('tbody');
    this.canvas = el('canvas', { id: 'policy-canvas' });
    root.append(
      el('h3', { text: 'Skill detail' }),
      this.picker.root,
      el('div', { class: 'row' },
        el('label', { for: 'detail-configuration', text: 'in' }), this.conf,
        el('label', { for: 'detail-start', text: 'from cell' }), this.start,
        el('label', { for: 'detail-light', text: 'light' }), this.light),
      this.summary,
      el('div', { class: 'detail-grid' },
        el('div', { class: 'trace-wrap' }, el('table', { class: 'trace', id: 'trace-table' },
          el('thead', {}, el('tr', {}, el('th', { text: 'Level Down' }), el('th', { text: 'Command' }), el('th', { text: 'Comments' }))),
          this.table)),
        this.canvas));
    for (const c of [this.conf, this.light]) c.addEventListener('change', () => this.render());
    // A start cell outside the grid, or one the trace refuses (a wall, a cell
    // cut off by walls), is answered on the page and the last traced cell stays.
    this.start.addEventListener('change', () => report(() => {
      const w = this.exp.config.world;
      const good = this.traced ?? w.start;
      intField(this.start, 'Skill detail, from cell', 0, w.width * w.height - 1, good);
      try {
        this.render();
      } catch (e) {
        this.start.value = String(good);
        this.render();
        throw e;
      }
    }));
    this.current = null;
  }

  /** Selects `skill` with its task's light and the start cell. */
  show(skill) {
    this.current = skill;
    this.picker.set([skill]);
    this.lightFor = null;
    this.onSkill?.(skill);
    this.render();
  }

  options() {
    const exp = this.exp;
    const w = exp.config.world;
    const before = this.picker.key;
    this.picker.update(this.choices, w);
    if (this.picker.key !== before) {
      // New choices (a new grid): the first skill again, unless one was
      // asked for before the first render.
      if (before === null && this.picker.byId.has(this.current)) this.picker.set([this.current]);
      else this.current = this.picker.value;
      this.onSkill?.(this.current);
    }
    const key = JSON.stringify([w.configurations.map((c) => c.name), w.lights, w.width * w.height, w.start, w.walls ?? []]);
    if (key !== this.worldKey) {
      this.worldKey = key;
      this.conf.replaceChildren(...w.configurations.map((c, i) => el('option', { value: i, text: c.name })));
      this.light.replaceChildren(...w.lights.map((l, i) => el('option', { value: i, text: `${i + 1}. ${l}` })));
      this.start.max = w.width * w.height - 1;
      // The world's start: never a wall, never cut off (a wall edit may have covered the cell shown before).
      this.start.value = w.start;
      this.traced = w.start;
      this.start.title = `The cell the trace starts from (0–${w.width * w.height - 1}; the world's start cell is ${w.start}${w.walls?.length ? '; not a wall, nor cut off by walls' : ''}).`;
      this.lightFor = null;
    }
    if (this.lightFor !== this.current) {
      this.lightFor = this.current;
      this.light.value = String(exp.defaultTraceLight(this.current));
    }
  }

  render() {
    const exp = this.exp;
    this.choices = exp.choices();
    if (!exp.isNested()) {
      this.summary.textContent = 'Traces belong to the nested learner; this run is flat.';
      this.table.replaceChildren();
      return;
    }
    this.options();
    const w = exp.config.world;
    const conf = Number(this.conf.value);
    const lightIndex = Number(this.light.value);
    const t = exp.trace(this.current, conf, Number(this.start.value), lightIndex);
    this.traced = t.start;
    this.table.replaceChildren(...t.commands.map((c) => el('tr', {},
      el('td', { text: String(c.depth) }),
      el('td', { class: 'cmd', text: `${'-'.repeat(c.depth)}> ${this.choices[c.choice].name}` }),
      el('td', { text: c.comment }))));
    this.summary.textContent = `${label(this.choices[this.current])} (${t.world}, start ${t.start}, ${t.light} light): ${t.reached ? `reached in ${t.steps} primitive steps` : `not reached within ${t.steps} steps`}.`;
    const policy = exp.policy(this.current, lightNames(this.choices).indexOf(w.lights[lightIndex]), conf);
    const view = exp.worldView();
    this.draw(w, view.floors[conf], view.walls, policy, t.cells);
  }

  draw(w, floors, walls, policy, route) {
    const size = cellSize(w.width, w.height, 300, 58);
    const g = { width: w.width, height: w.height, size };
    const ctx = fit(this.canvas, w.width, w.height, size);
    drawFloors(ctx, { ...g, floors, start: Number(this.start.value), walls });
    this.canvas.dataset.walls = walls.join(' ');
    drawPath(ctx, route, { ...g, fade: false, lineWidth: 5 });
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    const wall = new Set(walls);
    const open = policy.filter((p) => !wall.has(p.cell));
    for (const p of open) {
      const [x, y] = centre(p.cell, w.width, w.height, size);
      const c = p.choice === null ? null : this.choices[p.choice];
      const label = c === null ? '★' : c.primitive ? ARROWS[c.description] ?? c.name : c.name;
      ctx.font = c?.primitive ? `bold ${Math.round(size * 0.42)}px system-ui` : `bold ${Math.round(size * 0.24)}px ui-monospace, monospace`;
      ctx.fillStyle = floors[p.cell] === 'white' ? INK : '#fff';
      ctx.fillText(label, x, y + 4);
    }
    const dark = walls.length ? `; dark cells are walls (${walls.join(', ')})` : '';
    this.canvas.title = `${this.choices[this.current].name}'s greedy choice in each of the ${w.width} × ${w.height} cells (arrows: primitives; names: sub-skills; ★: its feature holds${dark}), and the traced route in orange. Values: ${open.map((p) => `${p.cell}: ${fmt(p.value, 1)}`).join(', ')}`;
  }
}
