// Words about the loaded world, for the views' captions, titles and
// tooltips: the grid and its numbering, the start cell, the configurations
// and the choices, all read from the configuration and the engine's
// `choices()` (never the paper's numbers). Pure functions; not a view.

/** "8 × 8". */
export function gridName(w) {
  return `${w.width} × ${w.height}`;
}

/** "a–b", or "a" when a = b. */
export function span(a, b) {
  return a === b ? String(a) : `${a}–${b}`;
}

/** The cells of row `r` (0 = bottom) as "a–b". */
export function rowCells(w, r) {
  return span(r * w.width, (r + 1) * w.width - 1);
}

/** How cells are numbered: "row-major from the bottom-left (0–7 bottom row, 56–63 top)". */
export function numbering(w) {
  const cells = w.width * w.height;
  if (cells === 1) return 'a single cell, 0';
  if (w.height === 1) return `${span(0, cells - 1)} from left to right, in one row`;
  if (w.width === 1) return `${span(0, cells - 1)} from the bottom up, in one column`;
  return `row-major from the bottom-left (${rowCells(w, 0)} bottom row, ${rowCells(w, w.height - 1)} top)`;
}

/** "World1 and World2", "World1, World2 and World3" (or `word` instead of "and"). */
export function list(items, word = 'and') {
  if (items.length <= 1) return items.join('');
  return `${items.slice(0, -1).join(', ')} ${word} ${items[items.length - 1]}`;
}

/** The choices of each group, in id order: [{ group, label, choices }]. */
export function groups(choices) {
  const out = [];
  for (const c of choices) {
    let g = out[out.length - 1];
    if (!g || g.group !== c.group) {
      g = { group: c.group, label: GROUP_LABEL[c.group] ?? c.group, choices: [] };
      out.push(g);
    }
    g.choices.push(c);
  }
  return out;
}

export const GROUP_LABEL = { primitive: 'primitives', light: 'lights', floor: 'floors', position: 'positions' };

/** "Q0–Q4" for a run of choices. */
export function nameSpan(cs) {
  return cs.length === 0 ? '' : cs.length === 1 ? cs[0].name : `${cs[0].name}–${cs[cs.length - 1].name}`;
}

/** "Q0–Q4 primitives, Q5–Q7 lights, Q8–Q10 floors, Q11–Q74 positions". */
export function groupRanges(choices) {
  return groups(choices).map((g) => `${nameSpan(g.choices)} ${g.label}`).join(', ');
}

/** The skill pursuing `colour` on the floor (the panel finder), if any. */
export function floorSkill(choices, colour) {
  return choices.find((c) => c.group === 'floor' && c.colour === colour);
}

/** The position skill of `cell`. */
export function positionSkill(choices, cell) {
  return choices.find((c) => c.group === 'position' && c.cell === cell);
}

/** Light names in the engine's order (its light codes are their indices). */
export function lightNames(choices) {
  return choices.filter((c) => c.group === 'light').map((c) => c.colour);
}

/** Every cell holding a panel in some configuration, ascending. */
export function panelCells(w) {
  return [...new Set(w.configurations.flatMap((c) => c.panels.map((p) => p.cell)))].sort((a, b) => a - b);
}

/** The colours of the panels in the world, in the engine's floor order. */
export function panelColours(w, choices) {
  const used = new Set(w.configurations.flatMap((c) => c.panels.map((p) => p.colour)));
  return choices.filter((c) => c.group === 'floor' && used.has(c.colour)).map((c) => c.colour);
}

/** Skills worth plotting first (as Figs. 5–6): the panel finders and the positions of the panels. */
export function keySkills(w, choices) {
  const ids = [
    ...panelColours(w, choices).map((col) => floorSkill(choices, col)?.id),
    ...panelCells(w).map((cell) => positionSkill(choices, cell)?.id),
  ].filter((u) => u !== undefined);
  return ids.length ? ids : choices.filter((c) => !c.primitive).slice(0, 4).map((c) => c.id);
}

/** "Q9 Find blue panel". */
export function label(c) {
  return `${c.name} ${c.description}`;
}
