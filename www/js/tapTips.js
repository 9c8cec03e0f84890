// Touch screens show no hover tooltips, so a tap on a part of an SVG chart
// (a bar of the bottom-up responses, a node or an edge of the structure
// graph) shows that part's <title>, what a mouse shows on hover, in a small
// box by the finger until the next tap or a scroll; and a form field focused
// by a touch (a learner parameter, a cell, the seed) shows its title — what
// it is and its allowed range — in the same box by the field while it has
// the focus. Mouse input is left to the browser's own tooltips.
import { el } from './dom.js';

/** Installs the tap tips for every SVG chart and every titled form field in the page. */
export function tapTips() {
  const tip = el('div', { class: 'tap-tip', id: 'tap-tip', role: 'status', hidden: true });
  document.body.append(tip);
  const hide = () => { tip.hidden = true; };
  /** Shows `text` centred on x, above `top` (or below `bottom` where there is no room). */
  const show = (text, x, top, bottom) => {
    tip.textContent = text;
    tip.hidden = false;
    const margin = 8;
    const { width, height } = tip.getBoundingClientRect();
    const left = Math.max(margin, Math.min(x - width / 2, document.documentElement.clientWidth - width - margin));
    const above = top - height - 8;
    tip.style.left = `${left}px`;
    tip.style.top = `${above >= margin ? above : bottom + 8}px`;
  };
  /** The field whose title is shown, while it has the focus. */
  let field = null;
  const showField = () => {
    const r = field.getBoundingClientRect();
    show(field.title, r.left + r.width / 2, r.top, r.bottom);
  };
  let touch = false;
  document.addEventListener('pointerdown', (ev) => { touch = ev.pointerType !== 'mouse'; }, true);
  document.addEventListener('pointerup', (ev) => {
    if (ev.pointerType === 'mouse') return;
    const text = titleOf(ev.target);
    if (text === null) return field === null && hide();
    field = null; // the finger's tip takes the box over from a focused field's
    show(text, ev.clientX, ev.clientY - 8, ev.clientY + 16);
  });
  document.addEventListener('focusin', (ev) => {
    const f = ev.target;
    if (!touch || !isField(f) || !f.title) return;
    field = f;
    showField();
  });
  document.addEventListener('focusout', (ev) => {
    if (ev.target !== field) return;
    field = null;
    hide();
  });
  // A scroll moves the finger's tip away from what it named; a field's tip follows its field
  // (a phone scrolls the focused field above the keyboard).
  window.addEventListener('scroll', () => (field === null ? hide() : showField()), { passive: true });
}

function isField(e) {
  return e instanceof HTMLInputElement || e instanceof HTMLSelectElement || e instanceof HTMLTextAreaElement;
}

/** The <title> of the SVG element `target` or of its nearest SVG ancestor that has one, else null. */
function titleOf(target) {
  for (let e = target; e instanceof SVGElement; e = e.parentNode) {
    const title = [...e.children].find((c) => c.tagName === 'title');
    if (title) return title.textContent;
  }
  return null;
}
