// Learner panel: the parameters of Nested Q-learning and its variants (docs/DESIGN.md §5),
// applied live; nested ↔ flat is a new run; "compare with
// flat" runs a flat learner beside the nested one on the same world stream.
// On top, the setting: the engine's named sets of the fields beyond the paper
// (paper-literal, the paper's algorithm; recommended, for larger worlds: the
// defaults of a version-2 experiment), with the one running shown ("custom"
// when the fields match none); then those fields themselves (initial_q,
// crystallise, share, share_across_completion, eta_q_crystallised,
// initial_q_position_moves, bottom_up_weight_crystallised, position_choices), and the skills
// crystallisation has frozen (./crystal.js). A field a version-1 experiment
// cannot hold upgrades it to version 2 (the engine does).
import { el, select, fmt, numberField } from '../dom.js';
import { editSection } from './editing.js';
import { CrystalView } from './crystal.js';
import { gridName } from './worldText.js';

/** What each named setting is, beside its name (its tooltip is the engine's `about`). */
const SETTING_LABEL = { 'paper-literal': "the paper's algorithm", recommended: 'for larger worlds' };
/** share_across_completion's values as the select holds them, and back. */
const ACROSS = [['true', 'with every skill'], ['terminal', 'with the skills it ends'], ['false', 'with none']];
const acrossValue = (v) => (v === 'true' ? true : v === 'false' ? false : v);
/** gamma: "diameter" or a number. */
const GAMMA = [['diameter', 'by the world\'s width'], ['number', 'a number']];
const INITIAL = [['zero', 'zero (the paper\'s)'], ['diameter', 'diameter (−cost of crossing the world)'], ['number', 'a number']];
/** initial_q_position_moves: null ("same") or a start value like initial_q's. */
const MOVES = [['same', 'as initial Q'], ...INITIAL];
const CRYSTAL = [
  ['window', 'window', 'Returns of a skill per judgement: its mean return over the window is compared with the previous window\'s. Integer, at least 2.', 1],
  ['improve', 'improve', 'Improvement, in standard errors of the difference of the two means, that counts as still learning (else the exploration fades).', 'any'],
  ['reopen', 'reopen', 'Drop, in standard errors, that re-opens the skill\'s exploration in full (the world or the rules changed).', 'any'],
  ['fade', 'fade', 'Factor on the skill\'s exploration scale per window without improvement, in [0, 1].', 'any'],
];

/** position_choices: what a position skill chooses among. */
const POSITION = [['all', 'every choice (the paper\'s)'], ['moves', 'the five moves']];
const SHARE = [
  ['off', 'off (the paper\'s)'],
  ['primitives', 'primitive steps'],
  ['returns', 'skill returns'],
  ['spatial', 'returns + steps for places'],
  ['all', 'steps and returns'],
];

const NUMBERS = [
  ['eta_q', 'η_Q', 'Learning rate of the Q tables (Eq. 12). Paper: 0.2. Range [0, 1].', 'any'],
  ['eta_b', 'η_B', 'Learning rate of the bottom-up responses B (Eq. 15). Paper: 0.01. Range [0, 1].', 'any'],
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

/** What a crystallised skill keeps, each weighted by c + (1 − c)·scale (1, absent: unchanged): [field, label, title]. */
const SETTLED = [
  ['eta_q_crystallised', 'η_Q when crystallised ×', 'The share of η_Q a crystallised skill learns at (eta_q_crystallised): a skill updates its Q at η_Q·(c + (1 − c)·scale), scale its exploration scale, so one that stops exploring also settles its values, and one whose exploration re-opens learns at η_Q again. 1: η_Q unchanged (the paper\'s; recommended 0.1). Range [0, 1].'],
  ['bottom_up_weight_crystallised', 'w_B when crystallised ×', 'The share of w_B·B a crystallised skill still chooses by (bottom_up_weight_crystallised): in its choice (Eq. 8) the bottom-up term is weighted by c + (1 − c)·scale, so a skill that stops exploring chooses by its own values. B learns only from runs that end by their own rule, so it over-rates a choice whose failing runs are cut off on the way; Q learns from every run. The top level, which chooses by B alone, is not affected. 1: w_B unchanged (the paper\'s; recommended 0.25). Range [0, 1].'],
];

export class LearnerPanel {
  /** `paperWorld`: the paper's world (the eq16 preset's), for the hint on larger grids. */
  constructor(root, { experiment, report, paperWorld }) {
    this.exp = experiment;
    this.report = report;
    this.paperWorld = paperWorld;
    this.inputs = {};
    this.settings = experiment.learnerSettings();
    const options = this.settings.map((s) => [s.name, SETTING_LABEL[s.name] ? `${s.name} (${SETTING_LABEL[s.name]})` : s.name]);
    this.setting = select([...options, ['custom', 'custom (matches none)']], options[0][0], { id: 'learner-setting', title: 'Which learner runs: the paper\'s algorithm, or the recommended defaults for larger worlds (a version-2 experiment\'s). Choosing one sets the start values, crystallisation and shared experience below (live; new start values take effect at the next reset).' });
    this.setting.querySelector('option[value="custom"]').disabled = true;
    this.settingNow = el('output', { id: 'learner-setting-now', for: 'learner-setting' });
    this.scaleHint = el('p', { class: 'hint warn', id: 'learner-scale-hint', hidden: true });
    this.gamma = this.startInput('gamma', GAMMA, 'The discount factor γ (Eq. 11): a number (the paper\'s 0.9), or "diameter" (the recommended learner\'s): 0.9 in a world at most 15 moves across, 1 − 1.5/D in a world D moves across beyond, so a route across a large world is still worth more than a loop.', () => this.exp.gamma(), { exact: true, valueTitle: 'Discount factor (Eq. 11). Paper: 0.9. Range [0, 1).' });
    this.gammaNow = el('output', { id: 'learner-gamma-now', for: 'learner-gamma', title: 'γ in this world' });
    this.initial = this.startInput('initial_q', INITIAL, 'Where every Q^f(x, u) starts: 0 (the paper\'s; optimistic, so every untried choice is tried in every state), "diameter" (minus the discounted cost of crossing the world once by its longest shortest path, from C, R_FEAT and the rules), or a number.', () => this.exp.initialQ());
    this.moves = this.startInput('initial_q_position_moves', MOVES, 'Where a position skill\'s primitive moves start (initial_q_position_moves): "as initial Q" (null; the paper\'s), or a start value of their own (recommended: 0). At 0 they are optimistic: each move is tried in each state until its value falls below the best known, and the position skills share what one step teaches. Measured: more runs near the optimum at 200 k steps, the first near-optimal policy on the largest grids some 100 k steps later.', () => this.exp.initialQPositionMoves());
    this.initialStart = el('output', { id: 'learner-initial_q-start', title: 'The value the setting resolves to in this world, with these costs and rules.' });
    this.crystallise = el('input', { id: 'learner-crystallise', type: 'checkbox', title: 'Crystallisation (paper §4): a skill\'s exploration fades while its returns stop improving and comes back in full when they drop. Off: exploration never fades (the paper\'s algorithm).' });
    this.crystalInputs = {};
    const crystalGrid = el('div', { class: 'learner-grid', id: 'learner-crystallise-fields' });
    for (const [key, text, title, step] of CRYSTAL) {
      const input = el('input', { id: `learner-crystallise-${key}`, type: 'number', step, class: 'short', title });
      input.addEventListener('change', () => this.edit((l) => {
        l.crystallise = { ...l.crystallise, [key]: numberField(input, `learner.crystallise.${key}`) };
      }));
      this.crystalInputs[key] = input;
      crystalGrid.append(el('label', { for: input.id, title, text }), input);
    }
    this.settledInputs = {};
    for (const [key, text, title] of SETTLED) {
      const input = this.numberInput(key, title, 'any', 'a number in [0, 1]');
      this.settledInputs[key] = input;
      crystalGrid.append(el('label', { for: input.id, title, text }), input);
    }
    this.share = select(SHARE, 'off', { id: 'learner-share', title: 'Shared experience (docs/DESIGN.md §8): each primitive step also updates every other skill\'s Q for that step, with the skill\'s own feature reward, end and choices; and/or a skill\'s completed run updates the skills it is valid experience for (not on the stack, their feature not passed on the way). "returns + steps for places" shares steps only with the position skills. Off: each skill learns from its own decisions only.' });
    this.share.addEventListener('change', () => this.edit((l) => { l.share = this.share.value; }));
    this.acrossCompletion = select(ACROSS, 'true', { id: 'learner-share-across-completion', title: 'Who shared experience tells of the step that completes the task, and of a run during which it was completed (docs/DESIGN.md §8). Such a step is followed by the jump back to the start, which depends on the configuration the state does not show: a skill that looks past it learns of a short cut that exists in one configuration only (measured: position skills that loop between two cells). "with the skills it ends": only the skills whose feature holds on that arrival, which end there and never look past it (a run that completed the task before its end: none). "with none": such experience is only the own of the skills that took it.' });
    this.acrossCompletion.addEventListener('change', () => this.edit((l) => { l.share_across_completion = acrossValue(this.acrossCompletion.value); }));
    this.position = select(POSITION, 'all', { id: 'learner-position_choices', title: 'What a position skill (one per cell) chooses among (position_choices): every choice open to a skill, other skills included (the paper\'s), or the five primitive moves only: its feature is one cell, reached by moves, and its greedy routes use nothing else. With moves only its values for other skills are never learned and no skill\'s run is shared with it.' });
    this.position.addEventListener('change', () => this.edit((l) => { l.position_choices = this.position.value; }));
    this.stratify = el('input', { id: 'learner-stratify', type: 'checkbox', title: 'Stratification (paper §4): a skill is a choice for other skills only once it is mastered (of its last 50 returns, 90 % reached its feature; locked again below 50 %); the top level may always choose it, so it keeps learning. Off: every skill is open to every skill.' });
    this.stratify.addEventListener('change', () => this.edit((l) => {
      // On: the engine's default rule (an empty object takes every default).
      l.stratify = this.stratify.checked ? {} : null;
    }));
    const crystalRoot = el('div', { class: 'crystal-view', id: 'crystal-view' });
    /** The crystallised skills and the log; main.js refreshes it with the analysis views. */
    this.crystals = new CrystalView(crystalRoot, { experiment });
    this.kind = select([['nested', 'nested (Digney)'], ['flat', 'flat Q-learning']], 'nested', { id: 'learner-kind', title: 'Nested Q-learning or the flat baseline (plain Q-learning over the 5 primitives). Changing it starts a new run.' });
    this.flat = el('input', { id: 'compare-flat', type: 'checkbox', title: 'Run a flat Q-learner beside the nested one, from step 0, on an identical world stream; both reward curves share one plot.' });
    this.mask = el('input', { id: 'mask-stack', type: 'checkbox', title: 'Skills already on the call stack cannot be chosen (default, measured). Off: self-invocation allowed, as the paper permits.' });
    const grid = el('div', { class: 'learner-grid' });
    const gammaTitle = this.gamma.kind.title;
    grid.append(el('label', { for: 'learner-gamma', title: gammaTitle, text: 'γ' }),
      el('span', { class: 'gamma' }, this.gamma.kind, this.gamma.value, this.gammaNow));
    for (const [key, label, title, step] of NUMBERS) {
      const input = this.numberInput(key, title, step);
      this.inputs[key] = input;
      grid.append(el('label', { for: input.id, title, text: label }), input);
    }
    for (const [key, label, title, options] of CHOICES) {
      const s = select(options, options[0][0], { id: `learner-${key}`, title });
      s.addEventListener('change', () => this.edit((l) => { l[key] = s.value; }));
      this.inputs[key] = s;
      grid.append(el('label', { for: s.id, title, text: label }), s);
    }
    const settingBox = el('fieldset', { class: 'learner-setting', id: 'learner-setting-box' },
      el('legend', { text: 'Which algorithm runs' }),
      el('div', { class: 'row' }, el('label', { for: 'learner-setting', text: 'Setting' }), this.setting),
      el('p', { class: 'hint' }, this.settingNow),
      this.scaleHint,
      el('div', { class: 'row' }, el('label', { for: 'learner-initial_q', text: 'initial Q' }), this.initial.kind, this.initial.value),
      el('div', { class: 'row' }, el('label', { for: 'learner-initial_q_position_moves', text: 'position skills\' moves start' }), this.moves.kind, this.moves.value),
      el('p', { class: 'hint' }, this.initialStart, ' New start values take effect at the next reset of the learner ("Reset learner"); the tables keep their values until then.'),
      el('div', { class: 'row' }, this.crystallise, el('label', { for: 'learner-crystallise', text: 'crystallisation (exploration fades, paper §4)' })),
      crystalGrid,
      el('div', { class: 'row' }, el('label', { for: 'learner-share', text: 'shared experience' }), this.share),
      el('div', { class: 'row' }, el('label', { for: 'learner-share-across-completion', text: 'a completion is shared' }), this.acrossCompletion),
      el('div', { class: 'row' }, el('label', { for: 'learner-position_choices', text: 'position skills choose among' }), this.position),
      el('div', { class: 'row' }, this.stratify, el('label', { for: 'learner-stratify', text: 'stratification (mastered skills only, below the top)' })));
    root.append(
      settingBox,
      el('div', { class: 'row' }, el('label', { for: 'learner-kind', text: 'Learner' }), this.kind),
      el('div', { class: 'row' }, this.flat, el('label', { for: 'compare-flat', text: 'compare with flat (same world stream)' })),
      grid,
      el('div', { class: 'row' }, this.mask, el('label', { for: 'mask-stack', text: 'skills on the stack are unavailable' })),
      crystalRoot,
    );
    this.setting.addEventListener('change', () => this.edit((l) => {
      const s = this.settings.find((x) => x.name === this.setting.value);
      if (!s) throw new Error(`learner setting: unknown "${this.setting.value}" (one of ${this.settings.map((x) => x.name).join(', ')})`);
      // Every field the engine lists for the setting (learnerSettings), its name and description aside.
      const { name: _, about: __, ...fields } = structuredClone(s);
      Object.assign(l, fields);
    }));
    this.crystallise.addEventListener('change', () => this.edit((l) => {
      // On: the recommended rule (the engine's), to be edited.
      const rule = this.settings.find((s) => s.crystallise)?.crystallise ?? null;
      l.crystallise = this.crystallise.checked ? structuredClone(rule) : null;
    }));
    this.kind.addEventListener('change', () => report(() => this.exp.edit('learner', (l) => { l.kind = this.kind.value; })));
    this.flat.addEventListener('change', () => report(() => this.exp.setCompareFlat(this.flat.checked)));
    this.mask.addEventListener('change', () => this.edit((l) => { l.mask_stack = this.mask.checked; }));
    for (const ev of ['rebuild', 'config', 'flat']) experiment.addEventListener(ev, () => this.render());
  }

  /**
   * A select of words or a number, and the number's input, edited live:
   * `learner[key]` is one of the words ("zero", "diameter"), a number or (when
   * `options` has "same") null. `inForce()` is the value it resolves to
   * here, where a new number starts (to two decimals unless `exact`).
   */
  startInput(key, options, title, inForce, { exact = false, valueTitle = 'The starting value (|value| at most 1e6).' } = {}) {
    const kind = select(options, options[0][0], { id: `learner-${key}`, title });
    const value = el('input', { id: `learner-${key}-value`, type: 'number', step: 'any', class: 'short', 'aria-label': `${key} value`, title: valueTitle });
    const words = options.map(([k]) => (k === 'same' ? 'null' : k === 'number' ? 'a number' : `"${k}"`));
    kind.addEventListener('change', () => this.edit((l) => {
      const k = kind.value;
      const number = exact ? inForce() : Math.round(inForce() * 100) / 100;
      l[key] = k === 'number' ? number : k === 'same' ? null : k;
    }));
    value.addEventListener('change', () => this.edit((l) => {
      l[key] = numberField(value, `learner.${key}`, `${words.slice(0, -1).join(', ')} or ${words.at(-1)}`);
    }));
    const show = (v) => {
      const number = typeof v === 'number';
      kind.value = number ? 'number' : v;
      value.hidden = !number;
      value.value = number ? v : '';
    };
    return { kind, value, show };
  }

  /** An input for the number `learner[key]`, edited live; anything but `what` is refused naming the field. */
  numberInput(key, title, step, what = 'a number') {
    const input = el('input', { id: `learner-${key}`, type: 'number', step, class: 'short', title });
    input.addEventListener('change', () => this.edit((l) => {
      l[key] = numberField(input, `learner.${key}`, what);
    }));
    return input;
  }

  /** Applies `change` to a copy of the learner's parameters; a refused edit shows those in force again. */
  edit(change) {
    editSection(this, 'learner', change);
  }

  render() {
    const exp = this.exp;
    const config = exp.config;
    const l = config.learner;
    this.kind.value = l.kind;
    for (const [key, input] of Object.entries(this.inputs)) input.value = l[key];
    this.mask.checked = l.mask_stack;
    this.flat.checked = exp.compareFlat;
    this.flat.disabled = l.kind !== 'nested';
    this.renderSetting(config);
    this.crystals.render();
  }

  /** The setting running, initial_q with its value in this world, crystallisation, the hint on larger grids. */
  renderSetting(config) {
    const exp = this.exp;
    const l = config.learner;
    const name = exp.setting() ?? 'custom';
    this.setting.value = name;
    this.setting.dataset.running = name;
    const what = name === 'custom' ? 'initial Q, crystallisation and shared experience match no named setting' : this.settings.find((s) => s.name === name)?.about ?? '';
    this.settingNow.value = `Running: ${name}. ${what} (configuration version ${config.version}).`;
    this.initial.show(l.initial_q ?? 'zero');
    this.gamma.show(l.gamma);
    this.gammaNow.value = l.gamma === 'diameter' ? `= ${fmt(exp.gamma(), 3)} here` : '';
    const moves = l.initial_q_position_moves ?? null;
    this.moves.show(moves ?? 'same');
    const flat = l.kind !== 'nested';
    this.moves.kind.disabled = flat;
    const start = `In this ${gridName(config.world)} world every Q starts at ${fmt(exp.initialQ(), 2)}`;
    this.initialStart.value = flat
      ? 'The flat learner\'s Q values always start at 0.'
      : moves === null ? `${start}.` : `${start}, the position skills' moves at ${fmt(exp.initialQPositionMoves(), 2)}.`;
    const rule = l.crystallise ?? null;
    this.crystallise.checked = rule !== null;
    for (const [key, input] of Object.entries(this.crystalInputs)) {
      input.disabled = rule === null;
      input.value = rule === null ? '' : rule[key];
    }
    for (const [key, input] of Object.entries(this.settledInputs)) {
      input.disabled = rule === null;
      input.value = l[key] ?? 1;
    }
    this.share.value = l.share ?? 'off';
    this.acrossCompletion.value = String(l.share_across_completion ?? true);
    this.acrossCompletion.disabled = this.share.value === 'off';
    this.position.value = l.position_choices ?? 'all';
    this.position.disabled = flat;
    this.stratify.checked = (l.stratify ?? null) !== null;
    const p = this.paperWorld;
    const larger = p && config.world.width * config.world.height > p.width * p.height;
    this.scaleHint.hidden = !(larger && name === 'paper-literal' && !flat);
    if (!this.scaleHint.hidden) {
      const cells = config.world.width * config.world.height;
      this.scaleHint.textContent = `This ${gridName(config.world)} grid is larger than the paper's world (${cells} cells against ${p.width * p.height}): here the paper-literal learner needs many millions of steps (on the largest grid, 0 of 5 seeds came near the optimum in 2 M steps, 3 of 6 in 10 M). The recommended setting is made for larger worlds.`;
    }
  }
}
