// Share: the whole experiment rides in the URL hash (the engine's v1 link
// codec). "Copy link" puts it on the clipboard, or, where the clipboard is
// refused, selects it in the read-only field for Ctrl+C.
import { el } from '../dom.js';

export class Share {
  constructor(root, { experiment, message }) {
    this.exp = experiment;
    this.field = el('input', { id: 'share-link', type: 'text', readonly: true, title: 'The link to this experiment: its configuration and seed. Opening it starts the same run from step 0.' });
    const copy = el('button', { id: 'copy-link', text: 'Copy link', title: 'Copy the link to the clipboard.' });
    root.append(el('div', { class: 'row' }, copy, this.field),
      el('p', { class: 'hint', text: 'The link holds the configuration and seed (not what was learned; export a snapshot for that), and, beside them, the engine\'s version and whether "compare with flat" is on. Opening it replays the run exactly with the same engine; a page running another version says so.' }));
    copy.addEventListener('click', async () => {
      this.update();
      try {
        await navigator.clipboard.writeText(this.field.value);
        message.info('Link copied to the clipboard.');
      } catch {
        this.field.focus();
        this.field.select();
        message.info('The clipboard is not available here: the link is selected, press Ctrl+C (⌘C) to copy it.');
      }
    });
    this.field.addEventListener('focus', () => this.field.select());
    for (const ev of ['rebuild', 'config']) experiment.addEventListener(ev, () => this.update());
  }

  update() {
    this.field.value = this.exp.url();
  }
}
