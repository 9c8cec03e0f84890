// The Seeds panel's N in the page's address: `#v1.…&seeds=8`, after the
// engine's link and outside it (the engine ignores everything from the
// first `&`), so it never enters the configuration or the checksum.

/** The raw `seeds=` value in `hash` (a string), or null when there is none. */
export function seedsParam(hash) {
  const m = /&seeds=([^&]*)/.exec(hash);
  if (!m) return null;
  try {
    return decodeURIComponent(m[1]);
  } catch {
    return m[1]; // a malformed escape: refused as it stands
  }
}

/** The hash suffix that carries N. */
export function seedsSuffix(n) {
  return `&seeds=${n}`;
}
