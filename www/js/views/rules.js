// Reward rules editor: an ordered table of rules (light, floor and position
// conditions, reward, completes), the default reward and what completes a
// task. Every edit applies at once to the rules in force, keeping what was
// learned (the §3.3 transfer experiment by hand).
import { el, select, numberField } from '../dom.js';
import { editSection } from './editing.js';

const LIGHTS = [['', 'any'], ['none', 'none'], ['blue', 'blue'], ['green', 'green']];
const FLOORS = [['', 'any'], ['white', 'white'], ['blue', 'blue'], ['green', 'green']];
const COMPLETION = [
  ['floor_matches_light', 'the floor has the light\'s colour'],
  ['marked_rules', 'a rule marked "completes" matches'],
];

export class RulesEditor {
  constructor(root, { experiment, report }) {
    this.exp = experiment;
    this.report = report;
    this.body = el('tbody');
    this.preset = select(experiment.presetNames().map((n) => [n, n]), 'eq16', { id: 'rules-preset', title: 'Rules of a preset (the first phase\'s rules for transfer).' });
    const usePreset = el('button', { id: 'rules-preset-apply', text: 'Use these rules', title: 'Replace the rules in force by the preset\'s, keeping everything learned.' });
    this.defaultReward = el('input', { id: 'default-reward', type: 'number', step: 'any', class: 'short', title: 'r_EXT when no rule matches (the −1 of Eqs. 16–18).' });
    this.completion = select(COMPLETION, 'floor_matches_light', { id: 'completion', title: 'What counts as completing a task (the light advances, the configuration may be re-drawn, the animat is placed).' });
    const add = el('button', { id: 'add-rule', text: 'Add rule', title: 'Append a rule (any light, any floor, any position, reward 0).' });
    this.phase = el('p', { class: 'hint', id: 'rules-phase' });
    root.append(
      el('div', { class: 'row' }, el('label', { for: 'rules-preset', text: 'Preset rules' }), this.preset, usePreset),
      el('table', { class: 'rules', id: 'rules-table' },
        el('thead', {}, el('tr', {}, ...['#', 'light', 'floor', 'position', 'reward', 'completes', ''].map((h) => el('th', { text: h })))),
        this.body),
      el('div', { class: 'row' }, add,
        el('label', { for: 'default-reward', text: 'otherwise reward' }), this.defaultReward),
      el('div', { class: 'row' }, el('label', { for: 'completion', text: 'A task completes when' }), this.completion),
      this.phase,
    );
    usePreset.addEventListener('click', () => report(() => {
      const preset = this.exp.presetConfig(this.preset.value).phases[0].rules;
      this.exp.edit('rules', (r) => Object.assign(r, preset)); // every field replaced
    }));
    add.addEventListener('click', () => this.edit((r) => r.rules.push({ light: null, floor: null, position: null, reward: 0, completes: false })));
    this.defaultReward.addEventListener('change', () => this.edit((r) => { r.default_reward = numberField(this.defaultReward, 'rules.default_reward'); }));
    this.completion.addEventListener('change', () => this.edit((r) => { r.completion = this.completion.value; }));
    for (const ev of ['rebuild', 'config']) experiment.addEventListener(ev, () => this.render());
  }

  /** Applies `change` to a copy of the rules in force; a refused edit shows the rules in force again. */
  edit(change) {
    editSection(this, 'rules', change);
  }

  /** Re-reads the rules in force when they differ from what is shown (phase changes too). */
  render(force = true) {
    const rules = this.exp.rules;
    const key = JSON.stringify(rules);
    if (!force && key === this.shown) return;
    this.shown = key;
    const cells = this.exp.config.world.width * this.exp.config.world.height;
    this.body.replaceChildren(...rules.rules.map((r, i) => this.row(r, i, rules.rules.length, cells)));
    this.defaultReward.value = rules.default_reward;
    this.completion.value = rules.completion;
    const view = this.exp.worldView();
    this.phase.textContent = this.exp.config.phases.length > 1
      ? `Editing the rules of phase "${view.phase_name}" (${view.phase + 1} of ${this.exp.config.phases.length}).`
      : '';
  }

  row(rule, i, n, cells) {
    const light = select(LIGHTS, rule.light ?? '', { 'aria-label': `rule ${i + 1} light`, title: 'The signal light this rule needs (any: no condition).' });
    const floor = select(FLOORS, rule.floor ?? '', { 'aria-label': `rule ${i + 1} floor`, title: 'The floor colour under the animat after the step.' });
    const pos = el('input', { type: 'number', min: 0, max: cells - 1, step: 1, class: 'short', placeholder: 'any', value: rule.position ?? '', 'aria-label': `rule ${i + 1} position`, title: `The cell the animat arrives at (0–${cells - 1}; empty: any).` });
    const reward = el('input', { type: 'number', step: 'any', class: 'short', value: rule.reward, 'aria-label': `rule ${i + 1} reward`, title: 'r_EXT when this rule is the first to match.' });
    const completes = el('input', { type: 'checkbox', checked: rule.completes, 'aria-label': `rule ${i + 1} completes`, title: 'Matching this rule completes the task (used when "a rule marked completes" is chosen below).' });
    const up = el('button', { class: 'small', text: '↑', title: 'Move up (the first matching rule wins).', disabled: i === 0 });
    const down = el('button', { class: 'small', text: '↓', title: 'Move down.', disabled: i === n - 1 });
    const del = el('button', { class: 'small', text: '✕', title: 'Remove this rule.' });
    const set = (f) => () => this.edit((r) => f(r.rules[i], r.rules));
    light.addEventListener('change', set((r) => { r.light = light.value || null; }));
    floor.addEventListener('change', set((r) => { r.floor = floor.value || null; }));
    pos.addEventListener('change', set((r) => { r.position = pos.value.trim() === '' ? null : numberField(pos, `rules.rules[${i}].position`); }));
    reward.addEventListener('change', set((r) => { r.reward = numberField(reward, `rules.rules[${i}].reward`); }));
    completes.addEventListener('change', set((r) => { r.completes = completes.checked; }));
    up.addEventListener('click', set((_, all) => all.splice(i - 1, 0, ...all.splice(i, 1))));
    down.addEventListener('click', set((_, all) => all.splice(i + 1, 0, ...all.splice(i, 1))));
    del.addEventListener('click', set((_, all) => all.splice(i, 1)));
    // data-label: the column's name, shown beside the field where a narrow
    // screen lays each rule out as a wrapped row instead of a table row.
    return el('tr', {}, el('td', { text: String(i + 1) }), el('td', { 'data-label': 'light' }, light),
      el('td', { 'data-label': 'floor' }, floor), el('td', { 'data-label': 'position' }, pos),
      el('td', { 'data-label': 'reward' }, reward), el('td', { 'data-label': 'completes' }, completes), el('td', {}, up, down, del));
  }
}
