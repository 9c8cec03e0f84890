// Crystallisation (paper §4) as the engine reports it: which skills are
// crystallised now (their exploration scale at or below the engine's
// threshold) and the newest events of its log, newest first — when a
// skill's exploration faded out, when a drop in its returns re-opened it,
// each with its step. Shown in the learner panel; re-drawn only when the
// engine's state changed.
import { el, int, fmt } from '../dom.js';
import { label } from './worldText.js';

const KIND = { crystallised: 'crystallised', reopened: 're-opened' };

export class CrystalView {
  constructor(root, { experiment }) {
    this.exp = experiment;
    this.summary = el('p', { class: 'hint', id: 'crystal-summary', 'aria-live': 'polite' });
    this.now = el('ul', { class: 'crystal-now', id: 'crystal-now', 'aria-label': 'Skills crystallised now' });
    this.log = el('ol', { class: 'crystal-log', id: 'crystal-log', 'aria-label': 'Crystallisation log, newest first' });
    this.logHead = el('h4', { text: 'Recent events (newest first)' });
    root.append(el('h3', { text: 'Crystallised skills' }), this.summary, this.now, this.logHead, this.log);
    this.key = null;
  }

  render() {
    const exp = this.exp;
    const c = exp.isNested() ? exp.crystal() : null;
    const key = c === null ? `${exp.isNested()}` : JSON.stringify([c.skills.map((s) => s.crystallised), c.log.length, c.log.at(-1)?.step, c.skills.filter((s) => s.scale < 1).length]);
    if (key === this.key) return;
    this.key = key;
    if (c === null) {
      this.summary.textContent = exp.isNested()
        ? 'Crystallisation is off: every skill explores with the full κ for ever (the paper\'s algorithm).'
        : 'Crystallisation belongs to the nested learner; this run is flat.';
      this.now.replaceChildren();
      this.log.replaceChildren();
      this.logHead.hidden = true;
      return;
    }
    const choices = exp.choices();
    const crystallised = c.skills.filter((s) => s.crystallised);
    const fading = c.skills.filter((s) => !s.crystallised && s.scale < 1).length;
    const reopened = c.skills.reduce((n, s) => n + s.reopened, 0);
    this.summary.textContent = `${crystallised.length} of ${c.skills.length} skills crystallised now (exploration at most ${fmt(100 * c.threshold, 0)} % of κ); ${fading} more fading; ${int(reopened)} re-opening${reopened === 1 ? '' : 's'} so far.`;
    this.now.replaceChildren(...crystallised.map((s) => el('li', {
      'data-choice': s.choice,
      title: `${label(choices[s.choice])}: exploration scale ${fmt(s.scale, 3)}${s.reopened ? `, re-opened ${s.reopened}×` : ''}`,
      text: s.name,
    })));
    this.logHead.hidden = c.log.length === 0;
    this.log.replaceChildren(...[...c.log].reverse().map((e) => el('li', {
      'data-choice': e.choice,
      'data-kind': e.kind,
      'data-step': e.step,
      class: e.kind,
      title: `${label(choices[e.choice])}: ${e.kind === 'reopened' ? 'its returns dropped, so its exploration came back in full' : 'its returns stopped improving, so its exploration faded out'}`,
      text: `step ${int(e.step)}: ${e.name} ${KIND[e.kind] ?? e.kind}`,
    })));
  }
}
