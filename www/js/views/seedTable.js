// Seeds: one row per finished seed (seed, reward per step over the last
// 10%, greedy reward per step, the optimum, each trace's shape, checksum),
// and one per failed seed with its worker's message. Clicking a finished
// row opens that seed in the main view. Rows carry data-seed and
// data-checksum (failed ones data-failed-seed) for the tests.
import { el, fmt } from '../dom.js';
import { shapeText } from '../seeds/exportRows.js';
import { rowsToDraw } from '../seeds/results.js';

/** Depth-2 calls shown per trace (the CSV has them all). */
const SHOWN_CALLS = 8;

export class SeedTable {
  constructor(root, { seeds, onOpen }) {
    this.seeds = seeds;
    this.onOpen = onOpen;
    this.table = el('table', { id: 'seeds-table', class: 'seeds-table' });
    root.append(el('div', { class: 'trace-wrap' }, this.table));
    this.shown = null;
  }

  render() {
    const r = this.seeds.results;
    const current = this.seeds.currentSeed;
    if (rowsToDraw(this, r, current) === null) return;
    this.table.replaceChildren(el('tr', {},
      el('th', { text: 'seed' }), el('th', { text: 'reward/step', title: 'Mean external reward per step over the last 10% of training.' }),
      el('th', { text: 'greedy', title: 'Mean external reward per step of the greedy policy over 10,000 steps, learning frozen and exploration off, from where training left the animat (a policy that loops only from some cell scores near −1 when training stops there).' }),
      el('th', { text: 'optimum' }), el('th', { text: 'trace shapes (depth 2)' }), el('th', { text: 'checksum' })));
    if (!r) return;
    const rows = [...r.rows.map((row) => ({ seed: row.seed, row })), ...[...r.failed].map(([seed, error]) => ({ seed, error }))]
      .sort((a, b) => a.seed - b.seed);
    for (const { seed, row, error } of rows) {
      if (error !== undefined) {
        this.table.append(el('tr', { class: 'failed', 'data-failed-seed': seed },
          el('td', { text: seed }), el('td', { colspan: 5, class: 'seed-error', text: `failed: ${error}` })));
        continue;
      }
      const rec = row.record;
      const tr = el('tr', {
        'data-seed': seed, 'data-checksum': rec.checksum, tabindex: 0, class: seed === current ? 'current' : null,
        title: `Open seed ${seed} in the main view.`,
      },
      el('td', { text: seed }), el('td', { text: fmt(rec.reward_per_step) }), el('td', { text: fmt(rec.greedy_reward_per_step) }),
      el('td', { text: fmt(rec.optimum_reward_per_step) }),
      el('td', { class: 'cmd', text: row.shapes.map((t) => `${t.trace}: ${shapeText(t, SHOWN_CALLS)}`).join('; ') }),
      el('td', { class: 'cmd', text: rec.checksum }));
      tr.addEventListener('click', () => this.onOpen(seed));
      tr.addEventListener('keydown', (e) => { if (e.key === 'Enter') this.onOpen(seed); });
      this.table.append(tr);
    }
  }
}
