// SPDX-License-Identifier: GPL-3.0-or-later
// The drawing being edited: strokes in drawing units (screen frame, y down), with undo/redo.
// Every edit replaces the stroke list (strokes are small), so history is a list of snapshots.

export const SNAP_FRACTION = 0.01; // T-junction tolerance: 1% of the drawing diagonal, as the server
// Points closer than this (fraction of the drawing diagonal) to the thinned line are dropped:
// far below the server's resampling (1% of the half-diagonal), so the mesh does not change.
export const THIN_FRACTION = 0.0005;
export const THIN_ABOVE = 2000; // points in a stroke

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
  load(strokes) { this.edit(thinLongStrokes(strokes)); }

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

// Pointer samples -> a stroke: drop near-duplicates, close it when it ends near its start
// (within CLOSE_FRACTION of its length, or closeDistance drawing units: a few screen pixels).
export const CLOSE_FRACTION = 0.08;
export function finishStroke(raw, diagonalHint, closeDistance = 0) {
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
  // A stroke that comes back near its start was meant to be closed (as Teddy does); a long
  // stroke needs the end to be far around (a U's ends are a third of its length apart).
  const closed = length > 0 && (gap < CLOSE_FRACTION * length || (gap < closeDistance && length > 4 * closeDistance));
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

// Long strokes thinned (they would otherwise freeze drawing and meshing); the rest copied
// exactly as saved.
export function thinLongStrokes(strokes) {
  const tolerance = THIN_FRACTION * bounds(strokes).diagonal;
  return strokes.map((s) => {
    const points = s.points.map((p) => [p[0], p[1]]);
    return { points: points.length > THIN_ABOVE ? thinStroke(points, tolerance, !!s.closed) : points, closed: !!s.closed };
  });
}

// Ramer-Douglas-Peucker (iterative, so a 10^6-point stroke cannot overflow the stack): keeps
// the points that deviate more than `tolerance` from the simplified line, and the ends.
export function thinStroke(points, tolerance, closed = false) {
  const n = points.length;
  if (n <= 3 || !(tolerance > 0)) return points;
  const keep = new Uint8Array(n);
  keep[0] = keep[n - 1] = 1;
  // A closed stroke's ends coincide: split it at its farthest point so the line is defined.
  let split = -1;
  if (closed) {
    let far = -1;
    for (let i = 1; i < n - 1; i++) {
      const d = Math.hypot(points[i][0] - points[0][0], points[i][1] - points[0][1]);
      if (d > far) { far = d; split = i; }
    }
    keep[split] = 1;
  }
  const stack = split > 0 ? [[0, split], [split, n - 1]] : [[0, n - 1]];
  while (stack.length) {
    const [a, b] = stack.pop();
    if (b - a < 2) continue;
    const [ax, ay] = points[a], [bx, by] = points[b];
    const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    let worst = -1, at = -1;
    for (let i = a + 1; i < b; i++) {
      const [px, py] = points[i];
      const t = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
      const d = Math.hypot(px - ax - t * dx, py - ay - t * dy);
      if (d > worst) { worst = d; at = i; }
    }
    if (worst > tolerance) { keep[at] = 1; stack.push([a, at], [at, b]); }
  }
  const out = [];
  for (let i = 0; i < n; i++) if (keep[i]) out.push(points[i]);
  return out;
}
