// The page's message line: what went wrong (the engine's error, which names
// the field) or what just happened. It stays in view at the top of the window
// (the stylesheet), wherever the edit was made. An error stays until
// dismissed or until the user's next action succeeds (`resolved`).
import { el } from '../dom.js';

export class Message {
  constructor(root) {
    this.text = el('span', { id: 'message-text' });
    const close = el('button', { class: 'close', text: '×', title: 'Dismiss this message.', 'aria-label': 'Dismiss' });
    this.root = root;
    root.append(this.text, close);
    root.hidden = true;
    close.addEventListener('click', () => this.clear());
  }

  error(text) {
    this.show(text, 'error');
  }

  info(text) {
    this.show(text, 'info');
    clearTimeout(this.timer);
    this.timer = setTimeout(() => { if (this.kind === 'info') this.clear(); }, 4000);
  }

  /** Information that stays until dismissed (or replaced). */
  note(text) {
    clearTimeout(this.timer);
    this.show(text, 'info');
  }

  show(text, kind) {
    this.kind = kind;
    this.text.textContent = text;
    this.root.className = `message ${kind}`;
    this.root.hidden = false;
  }

  /** A later action succeeded: an error it followed no longer applies. */
  resolved() {
    if (this.kind === 'error') this.clear();
  }

  clear() {
    this.root.hidden = true;
    this.kind = null;
  }
}
