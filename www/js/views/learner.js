// Learner panel: the parameters of Nested Q-learning and its variants (docs/DESIGN.md §5),
// applied live; nested ↔ flat is a new run; "compare with
// flat" runs a flat learner beside the nested one on the same world stream.
import { el, select } from '../dom.js';
import { editSection } from './editing.js';

const NUMBERS = [
  ['eta_q', 'η_Q', 'Learning rate of the Q tables (Eq. 12). Paper: 0.2. Range [0, 1].', 'any'],
  ['eta_b', 'η_B', 'Learning rate of the bottom-up responses B (Eq. 15). Paper: 0.01. Range [0, 1].', 'any'],
  ['gamma', 'γ', 'Discount factor (Eq. 11). Paper: 0.9. Range [0, 1).', 'any'],
  ['cost', 'C', 'Cost of a primitive step, r_LOW = −C (Eq. 10). Paper: 1.', 'any'],
  ['r_feat', 'R_FEAT', 'Penalty while a skill\'s feature does not hold (Eq. 7): r_FEAT = 0 when it holds, else −R_FEAT. Paper: 1.', 'any'],
  ['kappa', 'κ', 'Weight of the recency exploration bonus E = κ·√(steps since last tried in this state). Default 0.1.', 'any'],
  ['bottom_up_weight', 'w_B', 'Weight of B in a skill\'s choice, Q^f + w_B·B + E (Eq. 8). Default 2 (measured); 0 turns bottom-up control off below the top.', 'any'],
  ['max_skill_steps', 'skill cap', 'Primitive steps after which a skill invocation is aborted (keeps every run finite).', 1],
  ['max_depth', 'depth cap', 'Deepest call stack allowed.', 1],
];
const CHOICES = [
  ['bottom_up_in', 'B enters Eq. 8 for', 'Which choices\' B is added to a skill\'s choice: skills only (default, measured) or all choices, primitives included (the first reading of the paper).', [['skills', 'skills'], ['all', 'all choices']]],
  ['discount', 'discounting', 'smdp: discount inside a skill call and bootstrap with γ^K (default); per_decision: the paper\'s literal one γ per decision (Eq. 11).', [['smdp', 'SMDP (γ^K)'], ['per_decision', 'per decision (literal)']]],
  ['external_reward', 'r_EXT counted', 'once, at the level that issued the primitive (default), or at every level of the stack (literal reading).', [['once', 'once'], ['every_level', 'at every level']]],
];

export class LearnerPanel {
  constructor(root, { experiment, report }) {
    this.exp = experiment;
    this.report = report;
    this.inputs = {};
    this.kind = select([['nested', 'nested (Digney)'], ['flat', 'flat Q-learning']], 'nested', { id: 'learner-kind', title: 'Nested Q-learning or the flat baseline (plain Q-learning over the 5 primitives). Changing it starts a new run.' });
    this.flat = el('input', { id: 'compare-flat', type: 'checkbox', title: 'Run a flat Q-learner beside the nested one, from step 0, on an identical world stream; both reward curves share one plot.' });
    this.mask = el('input', { id: 'mask-stack', type: 'checkbox', title: 'Skills already on the call stack cannot be chosen (default, measured). Off: self-invocation allowed, as the paper permits.' });
    const grid = el('div', { class: 'learner-grid' });
    for (const [key, label, title, step] of NUMBERS) {
      const input = el('input', { id: `learner-${key}`, type: 'number', step, class: 'short', title });
      input.addEventListener('change', () => this.edit((l) => {
        const x = Number(input.value);
        if (input.value.trim() === '' || !Number.isFinite(x)) throw new Error(`learner.${key}: must be a number, got "${input.value}"`);
        l[key] = x;
      }));
      this.inputs[key] = input;
      grid.append(el('label', { for: input.id, title, text: label }), input);
    }
    for (const [key, label, title, options] of CHOICES) {
      const s = select(options, options[0][0], { id: `learner-${key}`, title });
      s.addEventListener('change', () => this.edit((l) => { l[key] = s.value; }));
      this.inputs[key] = s;
      grid.append(el('label', { for: s.id, title, text: label }), s);
    }
    root.append(
      el('div', { class: 'row' }, el('label', { for: 'learner-kind', text: 'Learner' }), this.kind),
      el('div', { class: 'row' }, this.flat, el('label', { for: 'compare-flat', text: 'compare with flat (same world stream)' })),
      grid,
      el('div', { class: 'row' }, this.mask, el('label', { for: 'mask-stack', text: 'skills on the stack are unavailable' })),
    );
    this.kind.addEventListener('change', () => report(() => this.exp.edit('learner', (l) => { l.kind = this.kind.value; })));
    this.flat.addEventListener('change', () => report(() => this.exp.setCompareFlat(this.flat.checked)));
    this.mask.addEventListener('change', () => this.edit((l) => { l.mask_stack = this.mask.checked; }));
    for (const ev of ['rebuild', 'config', 'flat']) experiment.addEventListener(ev, () => this.render());
  }

  /** Applies `change` to a copy of the learner's parameters; a refused edit shows those in force again. */
  edit(change) {
    editSection(this, 'learner', change);
  }

  render() {
    const l = this.exp.config.learner;
    this.kind.value = l.kind;
    for (const [key, input] of Object.entries(this.inputs)) input.value = l[key];
    this.mask.checked = l.mask_stack;
    this.flat.checked = this.exp.compareFlat;
    this.flat.disabled = l.kind !== 'nested';
  }
}
