// "About this run": what is running and where it stands, with the engine's
// checksum of the whole simulation — two runs with equal checksums went the
// same way. The checksum (≈10 ms, a quarter of a second on 8 × 8) is
// computed only while paused, and only when the run changed. Also the
// engine's version, in the footer.
import { el, int } from '../dom.js';

export class About {
  constructor(root, { experiment, runner, version }) {
    this.exp = experiment;
    this.runner = runner;
    const v = experiment.engineVersion();
    version.textContent = `nestedq ${v.crate} (commit ${v.commit})`;
    version.title = `The engine's version tag, carried by every share link: ${v.tag}. A link made by another version opens with a note, since its run may differ.`;
    this.what = el('span', { id: 'about-what' });
    this.steps = el('span', { id: 'about-steps' });
    this.sum = el('span', { id: 'about-sum' });
    this.checksum = el('code', { id: 'about-checksum', title: 'A digest of the whole simulation (world, its RNG, tables, statistics). The same link run for the same number of steps gives the same checksum, in any browser and on the CLI.' });
    // Any event may change the simulation without a step (an edit, a reset, a placement).
    this.changes = 0;
    for (const ev of ['rebuild', 'config', 'reset', 'flat', 'placed']) experiment.addEventListener(ev, () => { this.changes++; });
    root.append(el('span', { class: 'about-label', text: 'About this run: ' }), this.what, ' · step ', this.steps, ' · reward sum ', this.sum, ' · checksum ', this.checksum);
  }

  render() {
    const exp = this.exp;
    const c = exp.config;
    const running = this.runner.playing || this.runner.busy;
    this.what.textContent = `${c.preset ?? 'custom'} · ${c.learner.kind}${exp.compareFlat ? ' + flat' : ''} · seed ${c.seed}`;
    this.steps.textContent = int(exp.steps());
    this.sum.textContent = int(exp.rewardSum());
    if (running) {
      this.checksum.textContent = '(pause to compute)';
      this.summed = null;
    } else {
      const key = `${exp.steps()}/${this.changes}`;
      if (key !== this.summed) {
        this.summed = key;
        this.checksum.textContent = exp.checksum();
      }
    }
  }
}
