// Export and import: a snapshot of the whole run (configuration, learned
// tables, statistics, RNG states) as a JSON file, re-opened exactly with
// fromSnapshot; the performance curves as CSV; the grid as PNG.
import { el, download } from '../dom.js';
import { pngButton } from './plotTools.js';

export class ExportImport {
  constructor(root, { experiment, runner, report, message }) {
    this.exp = experiment;
    const snap = el('button', { id: 'export-snapshot', text: 'Save snapshot', title: 'Download the whole run — configuration, everything learned, statistics, random-number states — as JSON. Importing it continues the run exactly.' });
    const file = el('input', { id: 'import-snapshot', type: 'file', accept: '.json,application/json', title: 'Open a snapshot saved by this page: the run continues exactly where it was saved.' });
    const csv = el('button', { id: 'export-csv', text: 'Performance CSV', title: 'Download every choice\'s mean performance per time bucket (Figs. 5–6) as CSV.' });
    root.append(
      el('div', { class: 'row' }, snap, el('label', { for: 'import-snapshot', text: 'Import snapshot' }), file),
      el('div', { class: 'row' }, csv, pngButton(() => document.querySelector('#world-canvas'), 'world', 'Download the world view as world.png.'),
        el('span', { class: 'hint', text: 'PNG buttons on each plot save that plot.' })),
    );
    snap.addEventListener('click', () => report(() => {
      download(new Blob([this.exp.snapshot()], { type: 'application/json' }), `${this.stem()}.snapshot.json`);
    }));
    csv.addEventListener('click', () => report(() => download(new Blob([this.csv()], { type: 'text/csv' }), `${this.stem()}.performance.csv`)));
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      if (!f) return;
      const text = await f.text();
      file.value = '';
      runner.pause();
      runner.cancel();
      report(() => {
        try {
          this.exp.loadSnapshot(text);
        } catch (e) {
          throw new Error(`This snapshot could not be opened: ${e.message}. The current run is unchanged.`);
        }
        message.info(`Snapshot ${f.name} opened at step ${this.exp.steps()}.`);
      });
    });
  }

  stem() {
    const c = this.exp.config;
    return `nestedq-${c.preset ?? 'custom'}-seed${c.seed}-step${this.exp.steps()}`;
  }

  csv() {
    const exp = this.exp;
    const choices = exp.choices();
    const perf = exp.performance();
    const w = exp.performanceWidth();
    const n = choices.length;
    const buckets = perf.length / n;
    const lines = [['step_from', 'step_to', ...choices.map((c) => c.name)].join(',')];
    for (let i = 0; i < buckets; i++) {
      const row = [i * w, (i + 1) * w];
      for (let u = 0; u < n; u++) {
        const v = perf[u * buckets + i];
        row.push(Number.isFinite(v) ? v : '');
      }
      lines.push(row.join(','));
    }
    return lines.join('\n') + '\n';
  }
}
