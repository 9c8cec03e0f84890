// Small DOM helpers. Every piece of text goes in through textContent or
// value, never innerHTML, so names from a link or snapshot cannot inject markup.

/** An element with attributes (`class`, `title`, `for`, …) and children. */
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'text') e.textContent = v;
    else if (k === 'value') e.value = v;
    else if (k === 'checked') e.checked = !!v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) {
    if (c !== null && c !== undefined) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes and children. */
export function svg(tag, attrs = {}, ...children) {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null) continue;
    if (k === 'text') e.textContent = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, String(v));
  }
  for (const c of children.flat()) if (c) e.append(c);
  return e;
}

export const $ = (sel, root = document) => root.querySelector(sel);

/** A `<select>` of [value, label] pairs. */
export function select(options, value, attrs = {}) {
  const s = el('select', attrs);
  for (const [v, label] of options) s.append(el('option', { value: v, text: label }));
  s.value = value;
  return s;
}

/**
 * The finite number typed in `input`; otherwise an error naming `field` and
 * `what` it must be. A number input the browser cannot read gives '': "no number".
 */
export function numberField(input, field, what = 'a number') {
  const text = input.value.trim();
  const x = Number(text);
  if (text !== '' && Number.isFinite(x)) return x;
  throw new Error(`${field}: must be ${what}, got ${text === '' ? 'no number' : `"${input.value}"`}`);
}

/**
 * The whole number typed in `input`, if it lies in [min, max]. Otherwise the
 * field shows `fallback` again (what is in force) and the error names `field`
 * and the range. A number input the browser cannot read gives '' (nothing).
 */
export function intField(input, field, min, max, fallback) {
  const text = input.value.trim();
  const n = text === '' ? NaN : Number(text);
  if (Number.isInteger(n) && n >= min && n <= max) return n;
  input.value = String(fallback);
  throw new Error(`${field}: must be an integer in [${min}, ${max}], got ${text === '' ? 'no number' : text}`);
}

/** Formats a number with a fixed number of decimals and a true minus sign. */
export function fmt(x, digits = 3) {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  return x.toFixed(digits).replace('-', '−');
}

/** An integer with thin-space thousands separators (1 000 000). */
export function int(x) {
  if (!Number.isFinite(x)) return '–';
  return Math.round(x).toLocaleString('en-US').replaceAll(',', '\u2009').replace('-', '−');
}

/** Offers `blob` as a file download named `name`. */
export function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
