// SPDX-License-Identifier: GPL-3.0-or-later
// Loading and saving drawings (JSON, SVG) and downloading exported meshes.
import { bounds } from './sketch-model.js';

export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// One <path> per stroke, in drawing units; Z marks a closed stroke. The viewBox starts at the
// origin (when the drawing is in positive coordinates) so readers get the same numbers back.
export function sketchToSvg(strokes) {
  const b = bounds(strokes);
  const pad = 10;
  const x = Number.isFinite(b.x0) ? Math.min(0, b.x0 - pad) : 0, y = Number.isFinite(b.y0) ? Math.min(0, b.y0 - pad) : 0;
  const w = Number.isFinite(b.x1) ? b.x1 + pad - x : 100, h = Number.isFinite(b.y1) ? b.y1 + pad - y : 100;
  const paths = strokes.map((s) => {
    const d = s.points.map(([px, py], i) => `${i ? 'L' : 'M'}${px} ${py}`).join(' ') + (s.closed ? ' Z' : '');
    return `  <path d="${d}" fill="none" stroke="black" stroke-width="2"/>`;
  });
  return `<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" viewBox="${x} ${y} ${w} ${h}" width="${w}" height="${h}">\n${paths.join('\n')}\n</svg>\n`;
}

// A smoothsketch-strokes JSON document -> strokes; throws an Error naming the stroke.
export function parseSketchJson(text) {
  const j = parseJson(text);
  if (!j || j.format !== 'smoothsketch-strokes' || !Array.isArray(j.strokes))
    throw new Error('not a smoothsketch-strokes file ("format" must be "smoothsketch-strokes" with a "strokes" array)');
  return parseStrokes(j.strokes);
}

// A drawing file: {strokes, curves}. A smoothsketch-completed document (the page saves one when
// its hidden contours were edited; `complete --json` writes one) also brings its curves, in the
// drawing frame (y down), to be meshed as they are; its strokes are the ones the page saved
// with it, else the curves' visible runs.
export function parseDrawingJson(text) {
  const j = parseJson(text);
  if (j?.format !== 'smoothsketch-completed') return { strokes: parseSketchJson(text), curves: null };
  if (!Array.isArray(j.curves) || !j.curves.length) throw new Error('a smoothsketch-completed file needs a "curves" array');
  const curves = j.curves.map((c, i) => {
    if (!c || !Array.isArray(c.points) || !Array.isArray(c.visible) || c.visible.length !== c.points.length)
      throw new Error(`curve ${i}: "points" and "visible" must be arrays of the same length`);
    const points = c.points.map((p, k) => {
      if (!Array.isArray(p) || p.length < 2 || !Number.isFinite(p[0]) || !Number.isFinite(p[1]))
        throw new Error(`curve ${i}, point ${k}: must be [x, y] with finite numbers`);
      return [p[0], -p[1]];
    });
    const label = Array.isArray(c.label) && c.label.length === points.length ? c.label : points.map(() => 0);
    return { points, visible: c.visible.map(Boolean), label, cusps: Array.isArray(c.cusps) ? c.cusps : [] };
  });
  return { strokes: Array.isArray(j.strokes) ? parseStrokes(j.strokes) : visibleRuns(curves), curves };
}

function parseJson(text) {
  try { return JSON.parse(text); } catch (e) { throw new Error(`not valid JSON: ${e.message}`); }
}

function parseStrokes(strokes) {
  return strokes.map((s, i) => {
    if (!s || !Array.isArray(s.points)) throw new Error(`stroke ${i}: "points" must be an array of [x, y]`);
    const points = s.points.map((p, k) => {
      if (!Array.isArray(p) || p.length < 2 || !Number.isFinite(p[0]) || !Number.isFinite(p[1]))
        throw new Error(`stroke ${i}, point ${k}: must be [x, y] with finite numbers`);
      return [p[0], p[1]];
    });
    return { points, closed: !!s.closed };
  });
}

// The visible stretches of closed curves as strokes: a wholly visible curve is a closed stroke.
function visibleRuns(curves) {
  const strokes = [];
  for (const { points, visible } of curves) {
    const n = points.length;
    if (visible.every(Boolean)) { strokes.push({ points: points.slice(), closed: true }); continue; }
    for (let i = 0; i < n; i++) {
      if (!visible[i] || visible[(i + n - 1) % n]) continue; // i starts a visible run
      const run = [points[i]];
      for (let k = i; visible[k % n]; k++) run.push(points[(k + 1) % n]);
      strokes.push({ points: run, closed: false });
    }
  }
  return strokes;
}

export function readFile(file) {
  return new Promise((resolve, reject) => {
    const r = new FileReader();
    r.onload = () => resolve(r.result);
    r.onerror = () => reject(r.error);
    r.readAsText(file);
  });
}
