// The per-seed table as files: CSV (one row per finished seed: the figures,
// each trace's shape, the checksum) and JSON lines, each line the engine's
// sweep record (SeedRun's `line`, the text `nestedq sweep` writes), so that
// `nestedq merge` reads the page's file as it reads the CLI's.

/** A CSV field, quoted when it must be. */
function field(v) {
  const s = v === null || v === undefined ? '' : String(v);
  return /[",\n\r]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s;
}

/** The trace labels of `rows`, in order of first appearance. */
function traces(rows) {
  const seen = [];
  for (const r of rows) for (const t of r.shapes) if (!seen.includes(t.trace)) seen.push(t.trace);
  return seen;
}

/** The depth-2 sequence of a trace, "(none)" if it called no skill, with "not reached" when it did not arrive. */
export function shapeText(t, most = Infinity) {
  const calls = t.sequence ? t.sequence.split(' ') : [];
  const seq = calls.length === 0 ? '(none)' : calls.length > most ? `${calls.slice(0, most).join(' ')} … (${calls.length} calls)` : t.sequence;
  return t.reached ? seq : `${seq} (not reached)`;
}

export function csv(rows) {
  const labels = traces(rows);
  const head = ['seed', 'reward_per_step', 'greedy_reward_per_step', 'optimum_reward_per_step', ...labels, 'checksum'];
  const lines = [head.map(field).join(',')];
  for (const r of rows) {
    const rec = r.record;
    const shapes = labels.map((l) => {
      const t = r.shapes.find((s) => s.trace === l);
      return t ? shapeText(t) : '';
    });
    lines.push([rec.seed, rec.reward_per_step, rec.greedy_reward_per_step, rec.optimum_reward_per_step, ...shapes, rec.checksum].map(field).join(','));
  }
  return lines.join('\n') + '\n';
}

/** The rows' sweep lines, by index, one per line. */
export function jsonLines(rows) {
  return [...rows].sort((a, b) => a.record.index - b.record.index).map((r) => r.line + '\n').join('');
}
