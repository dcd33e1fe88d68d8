// SPDX-License-Identifier: GPL-3.0-or-later
// The drawing being edited: strokes in drawing units (screen frame, y down), with undo/redo.
// Every edit replaces the stroke list (strokes are small), so history is a list of snapshots.

export const SNAP_FRACTION = 0.01; // T-junction tolerance: 1% of the drawing diagonal, as the server

export class SketchModel {
  constructor() {
    this.strokes = []; // [{points: [[x,y],...], closed: bool}]
    this.undoStack = [];
    this.redoStack = [];
    this.listeners = [];
  }

  onChange(fn) { this.listeners.push(fn); }
  emit() { for (const fn of this.listeners) fn(this); }

  edit(newStrokes) {
    this.undoStack.push(this.strokes);
    if (this.undoStack.length > 200) this.undoStack.shift();
    this.redoStack = [];
    this.strokes = newStrokes;
    this.emit();
  }

  add(stroke) { this.edit([...this.strokes, stroke]); }
  remove(i) { this.edit(this.strokes.filter((_, k) => k !== i)); }
  flip(i) {
    this.edit(this.strokes.map((s, k) => (k === i ? { ...s, points: [...s.points].reverse() } : s)));
  }
  clear() { if (this.strokes.length) this.edit([]); }
  load(strokes) { this.edit(strokes.map((s) => ({ points: s.points.map((p) => [p[0], p[1]]), closed: !!s.closed }))); }

  undo() {
    if (!this.undoStack.length) return false;
    this.redoStack.push(this.strokes);
    this.strokes = this.undoStack.pop();
    this.emit();
    return true;
  }
  redo() {
    if (!this.redoStack.length) return false;
    this.undoStack.push(this.strokes);
    this.strokes = this.redoStack.pop();
    this.emit();
    return true;
  }

  toJSON() {
    return { format: 'smoothsketch-strokes', version: 1, strokes: this.strokes.map((s) => ({ points: s.points, closed: s.closed })) };
  }
}

export function bounds(strokes, extra = []) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const s of strokes) for (const [x, y] of s.points) {
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  for (const [x, y] of extra) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
  return { x0, y0, x1, y1, diagonal: Number.isFinite(x0) ? Math.hypot(x1 - x0, y1 - y0) : 0 };
}

// Closest point to p on segment ab: [distance, point].
function toSegment(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
  const q = [a[0] + t * dx, a[1] + t * dy];
  return [Math.hypot(p[0] - q[0], p[1] - q[1]), q];
}

// Nearest point of any stroke to p, skipping the stretch of `self` within `skipArc` of the
// end being tested (a stroke's own end is never a T-junction with itself).
export function nearestOnStrokes(p, strokes, self = -1, atStart = false, skipArc = 0) {
  let best = { distance: Infinity, point: null, stroke: -1 };
  strokes.forEach((s, k) => {
    const pts = s.points;
    const n = pts.length;
    const segs = s.closed ? n : n - 1;
    let arc = 0;
    const order = [];
    for (let i = 0; i < segs; i++) order.push(i);
    if (k === self && !atStart) order.reverse();
    for (const i of order) {
      const a = pts[i], b = pts[(i + 1) % n];
      if (k === self) {
        // Skip segments that start within skipArc (along the stroke) of the tested end.
        const before = arc;
        arc += Math.hypot(b[0] - a[0], b[1] - a[1]);
        if (before < skipArc) continue;
      }
      const [d, q] = toSegment(p, a, b);
      if (d < best.distance) best = { distance: d, point: q, stroke: k };
    }
  });
  return best;
}

// Which open-stroke endpoints would become T-junctions (within tolerance of another stroke)
// and which stay free ends (cusps). The server decides; this is the page's live feedback.
export function endpointKinds(strokes, extraPoints = []) {
  const { diagonal } = bounds(strokes, extraPoints);
  const tol = SNAP_FRACTION * diagonal;
  const out = [];
  strokes.forEach((s, k) => {
    if (s.closed || s.points.length < 2) return;
    for (const atStart of [true, false]) {
      const p = atStart ? s.points[0] : s.points[s.points.length - 1];
      const near = nearestOnStrokes(p, strokes, k, atStart, 3 * tol);
      const t = near.distance <= tol;
      out.push({ stroke: k, start: atStart, position: p, kind: t ? 'T' : 'cusp', snap: t ? near.point : null, occluder: t ? near.stroke : -1 });
    }
  });
  return { tolerance: tol, endpoints: out };
}

// Pointer samples -> a stroke: drop near-duplicates, close it when it ends near its start.
export function finishStroke(raw, diagonalHint) {
  const pts = [];
  const minStep = Math.max(0.5, diagonalHint * 0.002);
  for (const p of raw) {
    const last = pts[pts.length - 1];
    if (!last || Math.hypot(p[0] - last[0], p[1] - last[1]) >= minStep) pts.push([round(p[0]), round(p[1])]);
  }
  if (pts.length < 3) return null;
  let length = 0;
  for (let i = 1; i < pts.length; i++) length += Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
  const gap = Math.hypot(pts[0][0] - pts.at(-1)[0], pts[0][1] - pts.at(-1)[1]);
  // Closed when the end comes back to the start: within 5% of the stroke's length.
  const closed = length > 0 && gap < 0.05 * length;
  if (closed) while (pts.length > 3 && Math.hypot(pts[0][0] - pts.at(-1)[0], pts[0][1] - pts.at(-1)[1]) < minStep) pts.pop();
  return { points: pts, closed };
}

function round(v) { return Math.round(v * 100) / 100; }

// Signed area on screen (y down): > 0 means clockwise as seen by the viewer.
export function screenArea(points) {
  let a = 0;
  for (let i = 0; i < points.length; i++) {
    const [x0, y0] = points[i], [x1, y1] = points[(i + 1) % points.length];
    a += x0 * y1 - x1 * y0;
  }
  return a / 2;
}
