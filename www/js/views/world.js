// World view: the grid with the current configuration's floors, the signal
// light, the animat and its recent path, the live call stack written as in
// the paper's tables (-> the top level's choice, --> what it called, …,
// ending with the primitive) and the running figures.
// Walls are dark cells. Clicking a cell puts the animat there (the engine
// refuses a wall or a cell cut off from the start, naming the position).
import { el, fmt, int } from '../dom.js';
import { fit, drawFloors, drawPath, drawAnimat, cellSize, cellAt } from '../grid.js';
import { numbering } from './worldText.js';

export class WorldView {
  constructor(root, { experiment, curves, report }) {
    this.exp = experiment;
    this.curves = curves;
    this.canvas = el('canvas', { id: 'world-canvas' });
    this.light = el('span', { class: 'light', id: 'light' });
    this.lightText = el('span', { id: 'light-text' });
    this.confText = el('span', { id: 'configuration-text' });
    this.stack = el('ol', { class: 'stack', id: 'stack', title: 'The call stack, outermost skill first, ending with the primitive just executed (the paper\'s "Level Down / Command" notation).' });
    this.stats = {
      steps: el('output', { id: 'stat-steps' }),
      completions: el('output', { id: 'stat-completions' }),
      sum: el('output', { id: 'stat-reward-sum' }),
      ma: el('output', { id: 'stat-reward-ma' }),
      optimum: el('output', { id: 'stat-optimum' }),
      phase: el('output', { id: 'stat-phase' }),
    };
    const stat = (label, out, title) => el('div', { class: 'stat', title }, el('span', { class: 'stat-label', text: label }), out);
    root.append(
      el('div', { class: 'world-top' },
        el('div', { class: 'light-box', title: 'The signal light. It advances through the light sequence at every task completion.' }, this.light, this.lightText),
        this.confText),
      this.canvas,
      el('div', { class: 'stats' },
        stat('steps', this.stats.steps, 'Primitive steps taken so far.'),
        stat('completions', this.stats.completions, 'Tasks completed (floor matches the light, or a rule marked as completing).'),
        stat('reward sum', this.stats.sum, 'Sum of the external reward r_EXT over all steps.'),
        stat('reward / step', this.stats.ma, 'External reward per step, moving average over the last 2 000 steps.'),
        stat('optimum', this.stats.optimum, 'The best achievable reward per step under the rules in force (value iteration over the belief about the configuration).'),
        stat('phase', this.stats.phase, 'The phase of the experiment (transfer has two: eq17 then eq18).')),
      el('h3', { text: 'Call stack' }),
      this.stack,
    );
    this.canvas.addEventListener('click', (ev) => report(() => {
      const view = this.view;
      const cell = cellAt(this.canvas, ev, view.width, view.height);
      if (cell !== null) this.exp.place(cell, view.configuration, view.light_index);
    }));
  }

  render() {
    const view = this.exp.worldView();
    this.view = view;
    const { width, height } = view;
    if (this.shape !== `${width}x${height}`) {
      this.shape = `${width}x${height}`;
      this.choices = this.exp.choices();
      this.canvas.title = this.describe(view);
    }
    const size = cellSize(width, height);
    const ctx = fit(this.canvas, width, height, size);
    const g = { width, height, size };
    drawFloors(ctx, { ...g, floors: view.floors[view.configuration], start: view.start, walls: view.walls });
    const walls = view.walls.join(' ');
    if (this.canvas.dataset.walls !== walls) {
      this.canvas.dataset.walls = walls;
      this.canvas.title = this.describe(view);
    }
    drawPath(ctx, view.path, g);
    drawAnimat(ctx, view.position, g);
    this.light.className = `light light-${view.light}`;
    this.lightText.textContent = `light: ${view.light}`;
    this.confText.textContent = `configuration: ${view.configuration_name}`;
    this.stats.steps.value = int(view.steps);
    this.stats.completions.value = int(view.completions);
    this.stats.sum.value = int(view.reward_sum);
    this.stats.ma.value = fmt(this.curves.movingAverage(), 3);
    const optimum = this.exp.optimum;
    this.stats.optimum.value = optimum === undefined ? 'too big to solve' : fmt(optimum, 3);
    this.stats.phase.value = view.phase_name;
    this.renderStack(view.stack);
  }

  /** The canvas's tooltip: the grid, its numbering, the walls, what is drawn. */
  describe(view) {
    const walls = view.walls.length ? ` Dark cells are walls (${view.walls.length}: ${view.walls.join(', ')}); the animat cannot enter them.` : '';
    return `The ${view.width} × ${view.height} gridworld, cells numbered ${numbering(view)}; the dashed square is the start cell. Blue and green squares are the panels of the current configuration; the orange trail is the animat's recent path.${walls} Click a cell to put the animat there (a flat baseline running beside it, "compare with flat", is not moved).`;
  }

  renderStack(stack) {
    const items = this.stack.children;
    while (items.length > stack.length) items[items.length - 1].remove();
    stack.forEach((s, i) => {
      let li = items[i];
      if (!li) {
        li = el('li', {}, el('code'), el('span', { class: 'desc' }));
        this.stack.append(li);
      }
      const text = `${'-'.repeat(s.depth)}> ${s.name}`;
      if (li.firstChild.textContent !== text) li.firstChild.textContent = text;
      const primitive = this.choices[s.choice]?.primitive;
      const desc = primitive ? s.description : `${s.description} (${s.steps} step${s.steps === 1 ? '' : 's'})`;
      if (li.lastChild.textContent !== desc) li.lastChild.textContent = desc;
      li.className = primitive ? 'primitive' : 'skill';
    });
    if (stack.length === 0 && !this.stack.dataset.empty) this.stack.dataset.empty = '1';
  }
}
