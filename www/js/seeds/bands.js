// Pointwise statistics over seeds for the Seeds views: the median and the
// interquartile range at each point of curves that share their x values
// (same experiment, same steps: the same sample points), and the share of
// seeds whose greedy policy is near the optimum. Pure functions.

/** The q-quantile (0…1) of sorted numbers, interpolated linearly between ranks. */
function quantile(sorted, q) {
  const at = (sorted.length - 1) * q;
  const lo = Math.floor(at);
  const hi = Math.ceil(at);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
}

/** { q1, median, q3 } of the finite numbers among `values`, or null when there are none. */
export function quartiles(values) {
  const s = values.filter((v) => v !== null && Number.isFinite(v)).sort((a, b) => a - b);
  if (s.length === 0) return null;
  return { q1: quantile(s, 0.25), median: quantile(s, 0.5), q3: quantile(s, 0.75) };
}

/**
 * The band of `curves` (each an array of [x, y | null], all with the same
 * x's): { x, q1, median, q3 } as arrays, null where no seed has a value.
 */
export function band(curves) {
  const len = Math.max(0, ...curves.map((c) => c.length));
  const out = { x: [], q1: [], median: [], q3: [] };
  for (let i = 0; i < len; i++) {
    out.x.push(curves.find((c) => c[i])?.[i][0] ?? null);
    const q = quartiles(curves.map((c) => c[i]?.[1] ?? null));
    out.q1.push(q?.q1 ?? null);
    out.median.push(q?.median ?? null);
    out.q3.push(q?.q3 ?? null);
  }
  return out;
}

/**
 * The share (0…1) of seeds whose greedy policy is near the optimum at each
 * greedy point (`near`, the engine's optimum::near_optimal): { x, share },
 * share null at a point where no seed knows its optimum.
 */
export function nearOptimum(rows) {
  const len = Math.max(0, ...rows.map((r) => r.greedy.length));
  const x = [];
  const share = [];
  for (let i = 0; i < len; i++) {
    const pts = rows.map((r) => r.greedy[i]).filter((p) => p);
    x.push(pts[0]?.step ?? null);
    const known = pts.filter((p) => typeof p.near === 'boolean');
    share.push(known.length ? known.filter((p) => p.near).length / known.length : null);
  }
  return { x, share };
}
