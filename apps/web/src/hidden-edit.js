// SPDX-License-Identifier: GPL-3.0-or-later
// Editing the hidden contours of a completed drawing (the paper's future work): handles on the
// hidden cusps and at the middle of each hidden arc, a drag that bends the arc smoothly between
// its fixed points, and the edited drawing as the smoothsketch-completed JSON /api/mesh reads.
// Curves are the server's overlay curves: {points (drawing frame, y down), visible, label, cusps}.

// A cusp of curve c between two hidden segments.
const hiddenCusp = (c, i) => {
  const n = c.points.length;
  return !c.visible[i] && !c.visible[(i + n - 1) % n] && (c.cusps || []).includes(i);
};

// Point indices from a to b going forward round curve c (both included).
function walk(c, a, b) {
  const n = c.points.length;
  const out = [a];
  for (let i = a; i !== b && out.length <= n; ) { i = (i + 1) % n; out.push(i); }
  return out;
}

// Every hidden run of every curve, cut at its hidden cusps into spans with fixed ends. A handle
// is a hidden cusp (moving the spans on both sides) or the middle of a span (moving that span).
// Each: {curve, point, kind: 'cusp' | 'arc', from, to} with [from, to] the points that follow it.
export function hiddenHandles(curves) {
  const handles = [];
  curves.forEach((c, k) => {
    const n = c.points.length;
    if (n < 3 || c.visible.every((v) => !v)) return; // a wholly hidden curve has no fixed point
    for (let s = 0; s < n; s++) {
      if (c.visible[s] || !c.visible[(s + n - 1) % n]) continue; // s starts a hidden run
      let e = s;
      while (!c.visible[e % n]) e++;
      const run = walk(c, s, e % n);
      const anchors = run.filter((i, j) => j === 0 || j === run.length - 1 || hiddenCusp(c, i));
      for (let j = 0; j + 1 < anchors.length; j++) {
        const span = walk(c, anchors[j], anchors[j + 1]);
        if (span.length > 2) handles.push({ curve: k, point: middleByArc(c, span), kind: 'arc', from: anchors[j], to: anchors[j + 1] });
        if (j > 0) handles.push({ curve: k, point: anchors[j], kind: 'cusp', from: anchors[j - 1], to: anchors[j + 1] });
      }
    }
  });
  return handles;
}

function middleByArc(c, span) {
  const arc = arcLengths(c, span);
  const half = arc.at(-1) / 2;
  let best = 1;
  for (let j = 1; j + 1 < span.length; j++) if (Math.abs(arc[j] - half) < Math.abs(arc[best] - half)) best = j;
  return span[best];
}

function arcLengths(c, span) {
  const arc = [0];
  for (let j = 1; j < span.length; j++) {
    const [ax, ay] = c.points[span[j - 1]], [bx, by] = c.points[span[j]];
    arc.push(arc[j - 1] + Math.hypot(bx - ax, by - ay));
  }
  return arc;
}

// Curves with handle h moved by (dx, dy) from `original` (the curves when the drag began): the
// handle moves fully, the span's ends not at all, smoothly in between (by arc length).
export function bend(original, h, dx, dy) {
  const curves = original.map((c) => ({ ...c, points: c.points.slice() }));
  const c = original[h.curve];
  const span = walk(c, h.from, h.to);
  const arc = arcLengths(c, span);
  const at = arc[span.indexOf(h.point)];
  const total = arc.at(-1);
  const smooth = (t) => t * t * (3 - 2 * t);
  span.forEach((i, j) => {
    const t = arc[j] <= at ? (at > 0 ? arc[j] / at : 1) : (total > at ? (total - arc[j]) / (total - at) : 1);
    const w = smooth(Math.max(0, Math.min(1, t)));
    const [x, y] = c.points[i];
    curves[h.curve].points[i] = [x + w * dx, y + w * dy];
  });
  return curves;
}

// The hidden cusps of edited curves (the overlay draws them as diamonds).
export function hiddenCuspPoints(curves) {
  const out = [];
  for (const c of curves) for (const i of new Set(c.cusps || [])) if (hiddenCusp(c, i)) out.push(c.points[i]);
  return out;
}

// smoothsketch-completed JSON (docs/formats.md) in drawing units, y up, as /api/mesh and
// `mesh COMPLETED.json` read it; `strokes` (the drawing as drawn, y down) rides along in saved
// files so that opening one restores the strokes too (readers of the format ignore it).
export function completedJson(curves, strokes = null) {
  return JSON.stringify({
    format: 'smoothsketch-completed', version: 1, coords: 'world-y-up',
    curves: curves.map((c) => ({ points: c.points.map(([x, y]) => [x, -y]), visible: c.visible, label: c.label, cusps: c.cusps || [] })),
    ...(strokes ? { strokes } : {}),
  });
}
