// "About this run": what is running and where it stands, with the engine's
// checksum of the whole simulation — two runs with equal checksums went the
// same way. The checksum (≈10 ms) is computed only while paused.
import { el, int } from '../dom.js';

export class About {
  constructor(root, { experiment, runner }) {
    this.exp = experiment;
    this.runner = runner;
    this.what = el('span', { id: 'about-what' });
    this.steps = el('span', { id: 'about-steps' });
    this.sum = el('span', { id: 'about-sum' });
    this.checksum = el('code', { id: 'about-checksum', title: 'A digest of the whole simulation (world, its RNG, tables, statistics). The same link run for the same number of steps gives the same checksum, in any browser and on the CLI.' });
    root.append(el('span', { class: 'about-label', text: 'About this run: ' }), this.what, ' · step ', this.steps, ' · reward sum ', this.sum, ' · checksum ', this.checksum);
  }

  render() {
    const exp = this.exp;
    const c = exp.config;
    const running = this.runner.playing || this.runner.busy;
    this.what.textContent = `${c.preset ?? 'custom'} · ${c.learner.kind}${exp.compareFlat ? ' + flat' : ''} · seed ${c.seed}`;
    this.steps.textContent = int(exp.steps());
    this.sum.textContent = int(exp.rewardSum());
    this.checksum.textContent = running ? '(pause to compute)' : exp.checksum();
  }
}
