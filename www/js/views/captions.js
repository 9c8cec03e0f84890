// The cards' captions and the help panel's opening, written from the world
// in the page: its grid and numbering, start cell, configurations, choices
// and the rules in force, so an 8 × 8 world is never described as the
// paper's. Fills every element under its root marked `data-caption`; the
// help entries marked "paper's world" (static, in index.html) describe the
// paper's world and say so.
import { fmt } from '../dom.js';
import { gridName, numbering, span, list, groups, nameSpan, floorSkill, panelCells, panelColours, positionSkill, label } from './worldText.js';

export class Captions {
  constructor(root, { experiment, paperWorld }) {
    this.exp = experiment;
    this.root = root;
    /** The paper's world (that of the default preset), to say whether this is it. */
    this.paperWorld = paperWorld;
  }

  render() {
    const exp = this.exp;
    const w = exp.config.world;
    const choices = exp.choices();
    const text = {
      world: this.world(w),
      reward: this.reward(w, exp.optimum),
      perf: this.perf(w, choices, exp.config.learner.cost),
      bottomup: this.bottomUp(w, choices, exp.rules),
      'help-intro': this.helpIntro(w, choices),
      'help-paper': this.isPaperWorld(w)
        ? 'This is the paper\'s world (§3), so the entries marked “paper\'s world” apply as written.'
        : `Entries marked “paper's world” describe the paper's gridworld of §3 and its results (its cells, skill numbers and step counts); in this ${gridName(w)} world those numbers differ.`,
    };
    for (const node of this.root.querySelectorAll('[data-caption]')) {
      const t = text[node.dataset.caption];
      if (t !== undefined && node.textContent !== t) node.textContent = t;
    }
  }

  isPaperWorld(w) {
    const p = this.paperWorld;
    const panels = (x) => JSON.stringify(x.configurations.map((c) => [...c.panels].sort((a, b) => a.cell - b.cell)));
    return w.width === p.width && w.height === p.height && w.start === p.start && panels(w) === panels(p);
  }

  world(w) {
    const names = w.configurations.map((c) => c.name);
    let conf;
    if (names.length === 1) conf = `One configuration (${names[0]}) holds the panels.`;
    else if (w.switching === 'random') conf = `Which configuration (${list(names, 'or')}) holds the panels is re-drawn at random at every completion, so the animat must search.`;
    else if (w.switching === 'alternate') conf = `The configurations (${list(names)}) take turns at every completion.`;
    else conf = `The configuration does not change by itself (${list(names)}; switch it in the editor).`;
    const after = { start: 'goes back to the start cell', stay: 'stays where it is', random: 'is put on a random cell' }[w.after_completion];
    return `The ${gridName(w)} gridworld: positions numbered ${numbering(w)}; the start cell is ${w.start}. `
      + `The light (in turn: ${w.lights.join(', ')}, advancing at every completion) tells the task: find the panel of its colour. `
      + `${conf}${after ? ` After a completion the animat ${after}.` : ''}`;
  }

  reward(w, optimum) {
    const opt = optimum === undefined
      ? 'none is drawn: this world is too big to solve exactly'
      : `${fmt(optimum, 3)} per step, by value iteration over the belief about the configuration`;
    const search = w.configurations.length > 1 && w.switching === 'random'
      ? ': it cannot remember having searched one place before the other, so it cannot learn the search'
      : '';
    return `r_EXT per primitive step over time (Eqs. 16–18 give the rewards). The dashed line is the optimum for the rules in force (${opt}). `
      + `Tick “compare with flat” in the learner panel to run plain Q-learning on the same world stream${search}.`;
  }

  perf(w, choices, cost) {
    const prims = choices.filter((c) => c.primitive);
    const spatial = panelCells(w).map((cell) => positionSkill(choices, cell)).filter(Boolean);
    const finders = panelColours(w, choices).map((col) => floorSkill(choices, col)).filter(Boolean);
    const first = spatial.length
      ? `The position skills of the panels' cells (${spatial.map((c) => `${c.name} position ${c.cell}`).join(', ')}) tend to improve first`
      : 'Position skills tend to improve first';
    const then = finders.length ? `; the panel finders built on them (${finders.map(label).join(', ')}) follow` : '; skills built on them follow';
    return `Every choice's performance — the return r_LOW an invocation hands back to its caller (Eqs. 9–10) — over time, as in Figs. 5–6. `
      + `Primitives (${nameSpan(prims)}) always perform −C (${fmt(-cost, 2)}). ${first}${then}: control structures converge bottom-up.`;
  }

  bottomUp(w, choices, rules) {
    const pays = [];
    for (const light of [...new Set(w.lights)]) {
      const skill = floorSkill(choices, light);
      const rule = rules.rules.find((r) => r.light === light && r.floor === light);
      if (skill) pays.push(`${skill.name} under ${light}${rule ? `, about ${rule.reward > 0 ? '+' : ''}${fmt(rule.reward, Number.isInteger(rule.reward) ? 0 : 2)}` : ''}`);
    }
    const expect = pays.length
      ? ` At the start cell (${w.start}), under each light the skill finding that light's panel should stand out once trained, near what its task pays (${pays.join('; ')}).`
      : '';
    return `B^u(x) (Eqs. 14–15): the reinforcement choice u met on arriving at its feature, learned where u was invoked (Fig. 7).${expect} Grey bars are choices the top level may not make in this state.`;
  }

  helpIntro(w, choices) {
    const g = Object.fromEntries(groups(choices).map((x) => [x.group, x.choices]));
    const names = (cs) => (cs ?? []).map((c) => c.colour).join(', ');
    const cells = w.width * w.height;
    const finders = (g.floor ?? []).filter((c) => c.colour !== 'white').map((c) => `${c.name} ${c.description.toLowerCase()}`);
    const prims = g.primitive ?? [];
    return `The animat senses three things: the light (${names(g.light)}), the floor under it (${names(g.floor)}) and its position (${span(0, cells - 1)} in this ${gridName(w)} world). `
      + 'Every value of every sensor is a feature, and every feature gets a skill that tries to make it true: '
      + `${nameSpan(g.light ?? [])} the lights, ${nameSpan(g.floor ?? [])} the floors${finders.length ? ` (${finders.join(', ')})` : ''}, ${nameSpan(g.position ?? [])} the positions ${span(0, cells - 1)}. `
      + `With the ${prims.length} primitives ${nameSpan(prims)} (${prims.map((c) => c.description.toLowerCase()).join(', ')}) that makes ${choices.length} choices. `
      + 'Skills may call skills, and which ones do is learned, not designed.';
  }
}
