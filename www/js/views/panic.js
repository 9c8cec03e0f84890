// The engine stopped: a panic (a bug in the engine, never the user's input)
// leaves its instance unusable, so after the experiment's 'panic' the loop
// has stopped; this view shows the panic's message, freezes the page's
// controls and offers a reload, which opens the experiment in the address
// bar again from step 0.
import { el } from '../dom.js';

export class Panic {
  constructor(root, { experiment, freeze = [] }) {
    root.hidden = true;
    experiment.addEventListener('panic', () => {
      const reload = el('button', { id: 'panic-reload', class: 'primary', text: 'Reload', title: 'Reload the page: the experiment in the address bar starts again from step 0.' });
      reload.addEventListener('click', () => location.reload());
      root.replaceChildren(
        el('p', {}, el('strong', { text: 'The engine stopped with an internal error.' }),
          ' This is a bug in the playground, not in what you entered; what was learned in this run is lost. Reload to start the experiment again from step 0, and please report the message below with the link.'),
        el('pre', { id: 'panic-message', text: experiment.panicked }),
        el('div', { class: 'row' }, reload));
      root.hidden = false;
      for (const e of freeze) e.inert = true;
      reload.focus();
    });
  }
}
