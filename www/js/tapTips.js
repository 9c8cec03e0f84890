// Touch screens show no hover tooltips, so a tap on a part of an SVG chart
// (a bar of the bottom-up responses, a node or an edge of the structure
// graph) shows that part's <title>, what a mouse shows on hover, in a small
// box by the finger until the next tap or a scroll. Mouse input is left to
// the browser's own tooltips.
import { el } from './dom.js';

/** Installs the tap tips for every SVG chart in the page. */
export function tapTips() {
  const tip = el('div', { class: 'tap-tip', id: 'tap-tip', role: 'status', hidden: true });
  document.body.append(tip);
  const hide = () => { tip.hidden = true; };
  document.addEventListener('pointerup', (ev) => {
    if (ev.pointerType === 'mouse') return;
    const text = titleOf(ev.target);
    if (text === null) return hide();
    tip.textContent = text;
    tip.hidden = false;
    const margin = 8;
    const { width, height } = tip.getBoundingClientRect();
    const left = Math.max(margin, Math.min(ev.clientX - width / 2, document.documentElement.clientWidth - width - margin));
    const above = ev.clientY - height - 16;
    tip.style.left = `${left}px`;
    tip.style.top = `${above >= margin ? above : ev.clientY + 24}px`;
  });
  window.addEventListener('scroll', hide, { passive: true });
}

/** The <title> of the SVG element `target` or of its nearest SVG ancestor that has one, else null. */
function titleOf(target) {
  for (let e = target; e instanceof SVGElement; e = e.parentNode) {
    const title = [...e.children].find((c) => c.tagName === 'title');
    if (title) return title.textContent;
  }
  return null;
}
