// World editor: grid size (a new run), start cell, the panels of every
// configuration placed by clicking (white → blue → green → white) or
// dragging (also from one configuration's grid to another's), walls (in
// wall mode a click or tap toggles one; every configuration shares them),
// which configuration is current, the light sequence, switching and
// placement after a completion. Everything but the grid size applies live;
// a refused edit (a wall on the start, on a panel, one that cuts a panel
// off) shows the engine's message, which names the field.
import { el, select } from '../dom.js';
import { fit, drawFloors, cellAt, cellSize } from '../grid.js';
import { editSection } from './editing.js';

const NEXT = { undefined: 'blue', blue: 'green', green: undefined };
const SWITCHING = [['random', 'random (fair re-draw)'], ['alternate', 'alternate'], ['fixed', 'fixed']];
const AFTER = [['start', 'back to the start'], ['stay', 'stays where it is'], ['random', 'a random cell']];

const SIZE_NOTE = 'Changing the grid size needs a new run: press the button to start one.';

export class WorldEditor {
  constructor(root, { experiment, report }) {
    this.exp = experiment;
    this.report = report;
    const limits = experiment.limits();
    const num = (id, attrs) => el('input', { id, type: 'number', step: 1, class: 'short', ...attrs });
    this.width = num('grid-width', { min: 1, max: limits.max_side, title: `Columns (1–${limits.max_side}).` });
    this.height = num('grid-height', { min: 1, max: limits.max_side, title: `Rows (1–${limits.max_side}).` });
    this.resize = el('button', { id: 'grid-apply', text: 'New run with this size', title: 'The tables are sized by the grid, so a new size starts a new run. A panel outside the new grid moves to the nearest free cell inside it; the start and rule positions outside it move to the last cell; walls outside it go. The note below says what moved.' });
    this.start = num('start-cell', { min: 0, title: 'The start cell (where the animat is placed after a completion, with "back to the start").' });
    this.lights = el('input', { id: 'lights', type: 'text', title: 'The light sequence, advanced at every completion: blue, green or none, separated by commas.' });
    this.switching = select(SWITCHING, 'random', { id: 'switching', title: 'How the configuration changes at a completion.' });
    this.after = select(AFTER, 'start', { id: 'after-completion', title: 'Where the animat goes after a completion. "Back to the start" makes it search (Tables 1–4).' });
    this.grids = el('div', { class: 'config-grids', id: 'config-grids' });
    const addConf = el('button', { id: 'add-configuration', text: 'Add configuration', title: 'A new, empty panel layout.' });
    this.sizeNote = el('p', { class: 'hint', id: 'grid-note', text: SIZE_NOTE });
    this.wallMode = el('input', { id: 'wall-mode', type: 'checkbox', title: 'While on, a click or tap on a cell of any configuration\'s grid adds or removes a wall there (walls block movement and are the same in every configuration); panels are not moved.' });
    this.clearWalls = el('button', { id: 'clear-walls', class: 'small', text: 'Remove all walls', title: 'Take every wall away.' });
    this.wallNote = el('p', { class: 'hint', id: 'walls-note' });
    root.append(
      el('div', { class: 'row' }, el('label', { for: 'grid-width', text: 'Grid' }), this.width, '×', this.height, this.resize),
      this.sizeNote,
      el('div', { class: 'row' }, el('label', { for: 'start-cell', text: 'Start cell' }), this.start),
      el('div', { class: 'row' }, this.wallMode, el('label', { for: 'wall-mode', text: 'wall mode: a click toggles a wall' }), this.clearWalls),
      this.wallNote,
      this.grids,
      el('div', { class: 'row' }, addConf),
      el('div', { class: 'row' }, el('label', { for: 'lights', text: 'Light sequence' }), this.lights),
      el('div', { class: 'row' }, el('label', { for: 'switching', text: 'Configuration switching' }), this.switching),
      el('div', { class: 'row' }, el('label', { for: 'after-completion', text: 'After a completion the animat' }), this.after),
    );
    const resized = () => {
      const w = this.exp.config.world;
      const changed = Number(this.width.value) !== w.width || Number(this.height.value) !== w.height;
      if (changed) this.sizeNote.textContent = SIZE_NOTE;
      this.sizeNote.classList.toggle('invalid', changed);
      this.resize.classList.toggle('primary', changed);
    };
    this.width.addEventListener('input', resized);
    this.height.addEventListener('input', resized);
    this.resize.addEventListener('click', () => report(() => this.newSize()));
    this.start.addEventListener('change', () => this.edit((w) => { w.start = Number(this.start.value); }));
    this.lights.addEventListener('change', () => this.edit((w) => {
      w.lights = this.lights.value.split(/[\s,]+/).filter(Boolean).map((s) => s.toLowerCase());
    }));
    this.switching.addEventListener('change', () => this.edit((w) => { w.switching = this.switching.value; }));
    this.wallMode.addEventListener('change', () => this.renderGrids());
    this.clearWalls.addEventListener('click', () => this.edit((w) => { w.walls = []; }));
    this.after.addEventListener('change', () => this.edit((w) => { w.after_completion = this.after.value; }));
    addConf.addEventListener('click', () => this.edit((w) => {
      w.configurations.push({ name: `World${w.configurations.length + 1}`, panels: [] });
    }));
    for (const ev of ['rebuild', 'config']) experiment.addEventListener(ev, () => this.render());
    experiment.addEventListener('placed', () => this.refresh());
  }

  /** Applies `change` to a copy of the world; a refused edit shows the world in force again. */
  edit(change) {
    editSection(this, 'world', change);
  }

  /** A new run with the size in the inputs (the same size: the same experiment from step 0). */
  newSize() {
    const width = Number(this.width.value);
    const height = Number(this.height.value);
    const w = this.exp.config.world;
    if (width === w.width && height === w.height) {
      this.exp.restart();
      return;
    }
    const moved = this.exp.edit('world', (x) => { x.width = width; x.height = height; });
    this.sizeNote.textContent = `A new ${width} × ${height} run.${moved.length ? ` To fit it, ${moved.join('; ')}.` : ''}`;
  }

  /** Re-draws when the world switched configuration by itself (a completion). */
  refresh() {
    if (this.exp.worldView().configuration !== this.shownConfiguration) this.renderGrids();
  }

  render() {
    const w = this.exp.config.world;
    this.width.value = w.width;
    this.height.value = w.height;
    this.sizeNote.classList.remove('invalid');
    this.resize.classList.remove('primary');
    this.start.max = w.width * w.height - 1;
    this.start.value = w.start;
    this.lights.value = w.lights.join(', ');
    this.switching.value = w.switching;
    this.after.value = w.after_completion;
    const walls = w.walls ?? [];
    this.clearWalls.disabled = walls.length === 0;
    this.wallNote.textContent = walls.length
      ? `Walls (${walls.length}, shared by every configuration): ${[...walls].sort((a, b) => a - b).join(', ')}.`
      : 'No walls: every cell is free.';
    this.renderGrids();
  }

  /** The configurations' grids only (a completion switched the configuration: what is being typed stays). */
  renderGrids() {
    const w = this.exp.config.world;
    const view = this.exp.worldView();
    this.shownConfiguration = view.configuration;
    this.grids.replaceChildren(...w.configurations.map((c, i) => this.grid(w, c, i, view)));
  }

  grid(w, conf, i, view) {
    const title = this.wallMode.checked
      ? 'Wall mode: click or tap a cell to add or remove a wall (dark cells are walls).'
      : 'Click: white → blue → green. Drag a panel to move it, also onto another configuration. Dark cells are walls (wall mode edits them).';
    const walls = view.walls;
    const canvas = el('canvas', { 'data-configuration': i, 'data-walls': walls.join(' '), title });
    // Two small grids side by side; a large one (up to 16 × 16) gets 22 px a
    // cell, enough for a finger on a phone, and the grids wrap.
    const side = Math.max(w.width, w.height);
    const size = cellSize(w.width, w.height, side > 10 ? 22 * side : 230, 44);
    const floors = view.floors[i];
    drawFloors(fit(canvas, w.width, w.height, size), { width: w.width, height: w.height, floors, start: w.start, size, walls });
    const name = el('input', { type: 'text', value: conf.name, maxlength: 32, 'aria-label': `configuration ${i + 1} name`, title: 'The configuration\'s name.' });
    name.addEventListener('change', () => this.edit((x) => { x.configurations[i].name = name.value; }));
    const current = el('button', { class: 'small', text: view.configuration === i ? 'current' : 'make current', disabled: view.configuration === i, title: 'Switch the world to this configuration now (the animat stays where it is; a flat baseline running beside it keeps its own).' });
    current.addEventListener('click', () => this.report(() => {
      const now = this.exp.worldView(); // where the animat is now, not when this grid was drawn
      this.exp.place(now.position, i, now.light_index);
    }));
    const initial = el('input', { type: 'radio', name: 'initial-configuration', checked: w.initial_configuration === i, 'aria-label': `configuration ${i + 1} is the initial one`, title: 'The configuration a run (and "reset world") starts in.' });
    initial.addEventListener('change', () => this.edit((x) => { x.initial_configuration = i; }));
    const remove = el('button', { class: 'small', text: '✕', title: 'Remove this configuration.', disabled: w.configurations.length === 1 });
    remove.addEventListener('click', () => this.edit((x) => {
      x.configurations.splice(i, 1);
      if (x.initial_configuration >= x.configurations.length) x.initial_configuration = 0;
    }));
    this.dragging(canvas, w, i);
    return el('div', { class: `config-grid${view.configuration === i ? ' current' : ''}` },
      el('div', { class: 'row' }, name, current, remove), canvas,
      el('label', {}, initial, ' initial'));
  }

  /** Click cycles a cell's panel; a drag moves a panel, across grids too. In wall mode a click toggles a wall. */
  dragging(canvas, w, i) {
    canvas.addEventListener('pointerdown', (down) => {
      const from = cellAt(canvas, down, w.width, w.height);
      if (from === null) return;
      down.preventDefault();
      const up = (ev) => {
        window.removeEventListener('pointerup', up);
        const target = document.elementFromPoint(ev.clientX, ev.clientY);
        if (!(target instanceof HTMLCanvasElement) || target.dataset.configuration === undefined) return;
        const j = Number(target.dataset.configuration);
        const to = cellAt(target, ev, w.width, w.height);
        if (to === null) return;
        if (this.wallMode.checked) {
          if (j === i && to === from) this.toggleWall(from);
        } else if (j === i && to === from) this.cycle(i, from);
        else this.move(i, from, j, to);
      };
      window.addEventListener('pointerup', up);
    });
  }

  /** Adds a wall on `cell`, or takes it away (a version-1 experiment becomes version 2). */
  toggleWall(cell) {
    this.edit((w) => {
      const walls = w.walls ?? [];
      const k = walls.indexOf(cell);
      if (k >= 0) walls.splice(k, 1);
      else walls.push(cell);
      w.walls = walls;
    });
  }

  cycle(i, cell) {
    this.edit((w) => {
      const panels = w.configurations[i].panels;
      const k = panels.findIndex((p) => p.cell === cell);
      const next = NEXT[k < 0 ? undefined : panels[k].colour];
      if (k >= 0) panels.splice(k, 1);
      if (next) panels.push({ cell, colour: next });
    });
  }

  move(i, from, j, to) {
    this.edit((w) => {
      const src = w.configurations[i].panels;
      const k = src.findIndex((p) => p.cell === from);
      if (k < 0) return;
      const [panel] = src.splice(k, 1);
      const dst = w.configurations[j].panels;
      const taken = dst.findIndex((p) => p.cell === to);
      if (taken >= 0) dst.splice(taken, 1);
      dst.push({ cell: to, colour: panel.colour });
    });
  }
}
