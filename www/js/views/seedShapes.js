// Seeds: the trace-shape table of the top-level skills — for each greedy
// trace of the panel finders (from the start, under every configuration),
// which depth-2 sequences of skills occurred over the finished seeds and
// whether they reached their feature; in the paper's world also the
// paper's name for each (exact, functional, other). Counted by the engine
// (the same function as the CLI's report).
import { el } from '../dom.js';
import { shapeText } from '../seeds/exportRows.js';
import { rowsToDraw } from '../seeds/results.js';

/** Depth-2 calls shown per sequence (the whole one in its tooltip). */
const SHOWN_CALLS = 12;

export class SeedShapes {
  constructor(root, { experiment, seeds }) {
    this.exp = experiment;
    this.seeds = seeds;
    this.table = el('table', { class: 'seeds-shapes', id: 'seeds-shapes' });
    this.note = el('p', { class: 'hint' });
    root.append(el('div', { class: 'trace-wrap' }, this.table), this.note);
    this.shown = null;
  }

  render() {
    const r = this.seeds.results;
    const rows = rowsToDraw(this, r);
    if (rows === null) return;
    this.table.replaceChildren();
    if (rows.length === 0) {
      this.note.textContent = 'No finished seed yet.';
      return;
    }
    const counts = this.exp.shapeTable(rows.map((row) => row.shapes));
    if (counts.length === 0) {
      this.note.textContent = 'No traces: this learner has no skills to trace.';
      return;
    }
    const paper = rows.some((row) => row.shapes.some((t) => t.paper));
    this.table.append(el('tr', {},
      el('th', { text: 'trace' }), el('th', { text: 'depth-2 sequence' }), el('th', { text: 'reached' }),
      paper ? el('th', { text: 'the paper\'s shape' }) : null, el('th', { text: 'seeds' })));
    for (const [trace, shapes] of counts) {
      shapes.forEach((c, i) => {
        this.table.append(el('tr', { 'data-trace': trace },
          el('td', { text: i === 0 ? trace : '' }),
          el('td', { class: 'cmd', text: shapeText({ ...c, reached: true }, SHOWN_CALLS), title: c.sequence || null }),
          el('td', { text: c.reached ? 'yes' : 'no' }),
          paper ? el('td', { text: c.paper ?? '' }) : null,
          el('td', { text: `${c.seeds}/${rows.length}` })));
      });
    }
    this.note.textContent = paper
      ? 'Greedy traces from the start cell, learning frozen. "exact" is the paper\'s Tables 1–4, "functional" an optimal search through other sub-skills.'
      : 'Greedy traces from the start cell, learning frozen: the skills each panel finder called (depth 2) and whether it got there.';
  }
}
