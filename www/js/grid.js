// Drawing the gridworld on a canvas (floors, walls, routes, the animat),
// shared by the world view, the world editor and the skill detail.
// Positions are numbered row-major from the bottom-left, as in the paper:
// cell = row · width + column, row 0 at the bottom.

export const FLOOR = { white: '#f3f1ea', blue: '#2f6fd6', green: '#2e9e4f' };
export const LIGHT = { none: '#9a9a9a', blue: '#2f6fd6', green: '#2e9e4f' };
export const INK = '#1d2330';
/** A wall cell's fill (walls block movement; see `drawFloors`). */
export const WALL = '#3a3f4b';

/**
 * Sizes `canvas` for a width × height grid with cells of `cell` CSS pixels.
 * Only the CSS width is set: where the card is narrower (a phone), the
 * stylesheet's max-width shrinks it and its height follows the grid's ratio.
 */
export function fit(canvas, width, height, cell) {
  const dpr = window.devicePixelRatio || 1;
  const w = width * cell;
  const h = height * cell;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    canvas.style.width = `${w}px`;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

/** Top-left corner of `cell` in CSS pixels. */
export function origin(c, width, height, size) {
  const col = c % width;
  const row = Math.floor(c / width);
  return [col * size, (height - 1 - row) * size];
}

export function centre(c, width, height, size) {
  const [x, y] = origin(c, width, height, size);
  return [x + size / 2, y + size / 2];
}

/** The cell under a pointer event, or null outside the grid. */
export function cellAt(canvas, ev, width, height) {
  const r = canvas.getBoundingClientRect();
  const col = Math.floor(((ev.clientX - r.left) / r.width) * width);
  const rowFromTop = Math.floor(((ev.clientY - r.top) / r.height) * height);
  if (col < 0 || col >= width || rowFromTop < 0 || rowFromTop >= height) return null;
  return (height - 1 - rowFromTop) * width + col;
}

/** Floors, walls (dark cells), cell numbers and the start cell. */
export function drawFloors(ctx, { width, height, floors, start, size, walls = [] }) {
  ctx.clearRect(0, 0, width * size, height * size);
  ctx.font = `${Math.max(9, size * 0.16)}px system-ui, sans-serif`;
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const wall = new Set(walls);
  for (let c = 0; c < width * height; c++) {
    const [x, y] = origin(c, width, height, size);
    if (wall.has(c)) {
      drawWall(ctx, c, x, y, size);
      continue;
    }
    const floor = floors[c];
    ctx.fillStyle = FLOOR[floor] ?? FLOOR.white;
    ctx.fillRect(x, y, size, size);
    ctx.strokeStyle = '#c9c5b8';
    ctx.lineWidth = 1;
    ctx.strokeRect(x + 0.5, y + 0.5, size - 1, size - 1);
    ctx.fillStyle = floor === 'white' ? '#8a8678' : 'rgba(255,255,255,0.85)';
    ctx.fillText(String(c), x + 4, y + 3);
    if (c === start) {
      ctx.strokeStyle = INK;
      ctx.setLineDash([4, 3]);
      ctx.lineWidth = 2;
      ctx.strokeRect(x + 3, y + 3, size - 6, size - 6);
      ctx.setLineDash([]);
      ctx.fillStyle = floor === 'white' ? INK : '#fff';
      ctx.textAlign = 'right';
      ctx.textBaseline = 'bottom';
      ctx.fillText('start', x + size - 6, y + size - 5);
      ctx.textAlign = 'left';
      ctx.textBaseline = 'top';
    }
  }
}

/** One wall cell at (x, y): dark, with a light border and its number. */
function drawWall(ctx, c, x, y, size) {
  ctx.fillStyle = WALL;
  ctx.fillRect(x, y, size, size);
  ctx.strokeStyle = '#6b7080';
  ctx.lineWidth = 1;
  ctx.strokeRect(x + 0.5, y + 0.5, size - 1, size - 1);
  ctx.fillStyle = 'rgba(255,255,255,0.6)';
  ctx.fillText(String(c), x + 4, y + 3);
}

/** A route through cell centres, fading towards its oldest end. */
export function drawPath(ctx, cells, { width, height, size, colour = '255,140,0', fade = true, lineWidth = 4 }) {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.lineWidth = lineWidth;
  for (let i = 1; i < cells.length; i++) {
    // Only moves between neighbouring cells: the jump back to the start after a
    // completion (or a placement) is not a walk, and would cross walls.
    if (!adjacent(cells[i - 1], cells[i], width)) continue;
    const [x0, y0] = centre(cells[i - 1], width, height, size);
    const [x1, y1] = centre(cells[i], width, height, size);
    const a = fade ? 0.15 + (0.75 * i) / cells.length : 0.85;
    ctx.strokeStyle = `rgba(${colour},${a})`;
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
  }
}

/** Whether cells a and b (row-major, `width` columns) share a side. */
export function adjacent(a, b, width) {
  const [ra, ca] = [Math.floor(a / width), a % width];
  const [rb, cb] = [Math.floor(b / width), b % width];
  return Math.abs(ra - rb) + Math.abs(ca - cb) === 1;
}

export function drawAnimat(ctx, cell, { width, height, size }) {
  const [x, y] = centre(cell, width, height, size);
  ctx.fillStyle = INK;
  ctx.beginPath();
  ctx.arc(x, y, size * 0.2, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#fff';
  ctx.beginPath();
  ctx.arc(x - size * 0.06, y - size * 0.05, size * 0.045, 0, 2 * Math.PI);
  ctx.arc(x + size * 0.06, y - size * 0.05, size * 0.045, 0, 2 * Math.PI);
  ctx.fill();
}

/** Cell size that keeps a grid within `max` CSS pixels each way. */
export function cellSize(width, height, max = 420, cap = 84) {
  return Math.floor(Math.min(cap, max / width, max / height));
}
