// The one picker of choices, shared by the skill plot, the heatmap, the
// bottom-up chart and the skill detail: every choice the engine lists, in
// its groups (primitives, lights, floors, positions — the position skills
// laid out like the grid's cells, top row first), with a filter and, when
// several may be picked, "select group". Folded into a <details> whose
// summary says what is picked. Not a view: a part the views embed.
import { el } from '../dom.js';
import { groups, nameSpan, label } from './worldText.js';

const SHOWN_IN_SUMMARY = 6;

export class ChoicePicker {
  /**
   * `id` of the root; `title` names what is picked ("Plotted");
   * `multiple` (checkboxes) or one (radio buttons); `offer(c)` which
   * choices are offered; `defaults(choices, world)` the ids picked when a
   * new set of choices arrives; `onChange()` after the user changed the pick.
   */
  constructor({ id, title, multiple = true, offer = () => true, defaults, onChange }) {
    this.title = title;
    this.multiple = multiple;
    this.offer = offer;
    this.defaults = defaults;
    this.onChange = onChange;
    this.picked = new Set();
    this.key = null;
    this.summary = el('summary', { class: 'picker-summary' });
    this.filter = el('input', { type: 'search', class: 'picker-filter', placeholder: 'filter: name, skill or position', 'aria-label': `${title}: filter the choices` });
    this.body = el('div', { class: 'picker-groups' });
    const tools = el('div', { class: 'row' }, this.filter);
    if (multiple) {
      tools.append(
        el('button', { class: 'small', text: 'all', title: 'Pick every choice shown.', onclick: () => this.pickShown(null, true) }),
        el('button', { class: 'small', text: 'none', title: 'Pick none of the choices shown.', onclick: () => this.pickShown(null, false) }));
    }
    this.root = el('details', { class: 'picker', id }, this.summary, el('div', { class: 'picker-body' }, tools, this.body));
    this.filter.addEventListener('input', () => this.applyFilter());
  }

  /** The picked ids, ascending. */
  get ids() {
    return [...this.picked].sort((a, b) => a - b);
  }

  /** The one picked id (single picker). */
  get value() {
    return this.ids[0];
  }

  /** Picks `ids` (as the program, not the user: no onChange). */
  set(ids) {
    this.picked = new Set(ids);
    for (const box of this.boxes ?? []) box.checked = this.picked.has(Number(box.dataset.choice));
    this.summarise();
  }

  /** Shows `choices` (rebuilt only when they or the grid's shape changed). */
  update(choices, world) {
    const key = `${world.width}x${world.height}:${choices.map((c) => c.name).join(',')}`;
    if (key === this.key) return;
    this.key = key;
    this.choices = choices.filter(this.offer);
    this.byId = new Map(this.choices.map((c) => [c.id, c]));
    const last = this.choices[this.choices.length - 1];
    this.filter.title = `Show only the choices whose name or description contains this text${last ? ` (${last.name}, ${last.feature ?? last.description.toLowerCase()}, …)` : ''}.`;
    this.picked = new Set(this.defaults(this.choices, world).filter((u) => this.byId.has(u)));
    if (!this.multiple && this.picked.size === 0 && this.choices.length) this.picked.add(this.choices[0].id);
    this.boxes = [];
    this.body.replaceChildren(...groups(this.choices).map((g) => this.group(g, world)));
    this.applyFilter();
  }

  group(g, world) {
    const items = g.choices.map((c) => this.item(c));
    let list;
    if (g.group === 'position' && g.choices.every((c) => c.cell !== null && c.cell !== undefined)) {
      // Where the cells are: columns as in the grid, its top row first.
      list = el('div', { class: 'picker-cells', title: `The position skills, placed like their cells in the ${world.width} × ${world.height} grid (top row first).` });
      list.style.gridTemplateColumns = `repeat(${world.width}, max-content)`;
      const byCell = new Map(g.choices.map((c, i) => [c.cell, items[i]]));
      for (let row = world.height - 1; row >= 0; row--) {
        for (let col = 0; col < world.width; col++) list.append(byCell.get(row * world.width + col) ?? el('span'));
      }
    } else list = el('div', { class: 'picker-items' }, items);
    const legend = el('legend', { text: `${g.label} ${nameSpan(g.choices)}` });
    const set = el('fieldset', { class: 'picker-group', 'data-group': g.group }, legend);
    if (this.multiple) {
      set.append(el('div', { class: 'row' },
        el('button', { class: 'small', text: 'select group', 'data-select-group': g.group, title: `Pick every ${g.label.replace(/s$/, '')} choice shown.`, onclick: () => this.pickShown(g.group, true) }),
        el('button', { class: 'small', text: 'clear', title: `Pick none of the ${g.label} shown.`, onclick: () => this.pickShown(g.group, false) })));
    }
    set.append(list);
    return set;
  }

  item(c) {
    const box = el('input', {
      type: this.multiple ? 'checkbox' : 'radio',
      name: this.multiple ? undefined : `${this.root.id}-choice`,
      'data-choice': c.id,
      checked: this.picked.has(c.id),
      'aria-label': label(c),
    });
    this.boxes.push(box);
    box.addEventListener('change', () => {
      if (this.multiple) {
        if (box.checked) this.picked.add(c.id);
        else this.picked.delete(c.id);
      } else this.picked = new Set([c.id]);
      this.summarise();
      this.onChange?.();
    });
    return el('label', { class: 'pick', title: label(c) + (c.feature ? ` (${c.feature})` : '') }, box, c.name);
  }

  /** Picks (or drops) every choice of `group` (null: of all groups) that the filter shows. */
  pickShown(group, on) {
    for (const box of this.boxes) {
      const c = this.byId.get(Number(box.dataset.choice));
      if ((group !== null && c.group !== group) || box.closest('.pick').hidden) continue;
      box.checked = on;
      if (on) this.picked.add(c.id);
      else this.picked.delete(c.id);
    }
    this.summarise();
    this.onChange?.();
  }

  applyFilter() {
    const q = this.filter.value.trim().toLowerCase();
    for (const box of this.boxes) {
      const c = this.byId.get(Number(box.dataset.choice));
      const text = `${c.name} ${c.description} ${c.feature ?? ''}`.toLowerCase();
      box.closest('.pick').hidden = q !== '' && !text.includes(q);
    }
    for (const set of this.body.children) set.hidden = !set.querySelector('.pick:not([hidden])');
    this.summarise();
  }

  summarise() {
    const ids = this.ids;
    const names = ids.slice(0, SHOWN_IN_SUMMARY).map((u) => this.byId?.get(u)?.name ?? `#${u}`);
    if (!this.multiple) {
      const c = this.byId?.get(ids[0]);
      this.summary.textContent = `${this.title}: ${c ? label(c) : 'none'}`;
      return;
    }
    const more = ids.length > SHOWN_IN_SUMMARY ? ', …' : '';
    const n = this.choices?.length ?? 0;
    this.summary.textContent = `${this.title}: ${ids.length === n ? 'all' : names.join(', ') + more || 'none'} (${ids.length} of ${n})`;
  }
}
