// Seeds: a chosen skill's performance over time (Figs. 5–6), the median
// over the finished seeds with its interquartile band; the skill is picked
// from the choices of the experiment that was run.
import { el } from '../dom.js';
import { band } from '../seeds/bands.js';
import { BandPlot } from './seedBandPlot.js';
import { ChoicePicker } from './choicePicker.js';
import { keySkills, label } from './worldText.js';
import { rowsToDraw } from '../seeds/results.js';

export class SeedSkill {
  constructor(root, { seeds }) {
    this.seeds = seeds;
    this.picker = new ChoicePicker({
      id: 'seeds-skill-pick',
      title: 'Skill',
      multiple: false,
      offer: (c) => !c.primitive,
      defaults: (choices, world) => keySkills(world, choices).slice(0, 1),
      onChange: () => { this.shown = null; this.render(); },
    });
    root.append(this.picker.root);
    this.plot = new BandPlot(root, { id: 'seeds-skill-plot', name: 'seeds-skill-performance', yLabel: 'performance' });
    this.note = el('p', { class: 'hint', id: 'seeds-skill-note' });
    root.append(this.note);
    this.shown = null;
  }

  render() {
    const r = this.seeds.results;
    if (r) this.picker.update(r.choices, r.config.world);
    const u = this.picker.value;
    const rows = rowsToDraw(this, r, u);
    if (rows === null) return;
    if (rows.length === 0 || u === undefined) {
      this.plot.clear();
      this.note.textContent = rows.length === 0 ? 'No finished seed yet.' : 'No skill to show: this learner has only primitives.';
      return;
    }
    const curves = rows.map((row) => row.performance.starts.map((x, i) => [x, row.performance.values[u]?.[i] ?? null]));
    this.plot.draw(band(curves));
    this.note.textContent = `${label(r.choices[u])}: the mean return of its invocations, median and interquartile band over ${rows.length} seed${rows.length === 1 ? '' : 's'}.`;
  }
}
