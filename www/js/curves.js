// External reward per step over time, sampled from the experiment's running
// sums (nested and, when compared, flat). Each point covers at least `width`
// steps; when there are too many points, neighbours merge and the width
// doubles, so memory stays bounded however long the run.

const MAX_POINTS = 400;
const RECENT = 2000; // steps in the world view's moving average

export class Curves {
  constructor() {
    this.reset(null);
  }

  /** Starts over from `experiment`'s current sums (from zero when null). */
  reset(experiment) {
    this.width = 500;
    this.points = []; // {x0, x1, sum, fsteps, fsum}
    this.recent = []; // [steps, sum] per sample, for the moving average
    this.last = experiment ? this.read(experiment) : { steps: 0, sum: 0, fsteps: 0, fsum: 0 };
    this.version = (this.version ?? 0) + 1;
  }

  read(e) {
    return { steps: e.steps(), sum: e.rewardSum(), fsteps: e.flatSteps() ?? NaN, fsum: e.flatRewardSum() ?? NaN };
  }

  sample(experiment) {
    const now = this.read(experiment);
    if (now.steps < this.last.steps) this.reset(null);
    this.recent.push([now.steps, now.sum]);
    if (this.recent.length > 600) this.recent.splice(0, 300);
    if (now.steps - this.last.steps < this.width) return false;
    this.points.push({
      x0: this.last.steps,
      x1: now.steps,
      sum: now.sum - this.last.sum,
      fsteps: now.fsteps - this.last.fsteps,
      fsum: now.fsum - this.last.fsum,
    });
    this.last = now;
    if (this.points.length > MAX_POINTS) this.merge();
    this.version++;
    return true;
  }

  merge() {
    const out = [];
    for (let i = 0; i < this.points.length; i += 2) {
      const a = this.points[i];
      const b = this.points[i + 1];
      out.push(b ? { x0: a.x0, x1: b.x1, sum: a.sum + b.sum, fsteps: a.fsteps + b.fsteps, fsum: a.fsum + b.fsum } : a);
    }
    this.points = out;
    this.width *= 2;
  }

  /** Mean reward per step over roughly the last RECENT steps. */
  movingAverage() {
    const r = this.recent;
    if (r.length < 2) return NaN;
    const [s1, r1] = r[r.length - 1];
    let i = r.length - 2;
    while (i > 0 && s1 - r[i][0] < RECENT) i--;
    const [s0, r0] = r[i];
    return s1 > s0 ? (r1 - r0) / (s1 - s0) : NaN;
  }

  /** uPlot data: [x, nested reward/step, flat reward/step]. */
  data() {
    const x = this.points.map((p) => p.x1);
    const nested = this.points.map((p) => p.sum / (p.x1 - p.x0));
    const flat = this.points.map((p) => (p.fsteps > 0 ? p.fsum / p.fsteps : null));
    return [x, nested, flat];
  }
}
