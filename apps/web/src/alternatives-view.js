// SPDX-License-Identifier: GPL-3.0-or-later
// The ranked completions as small pictures (visible contours solid, hidden ones dashed) with
// what each would make in plain words; picking one meshes it.

const SVG = 'http://www.w3.org/2000/svg';
const W = 84, H = 60, PAD = 5;

// "one body", "two bodies", "with a hole", "two bodies, one hole", ...
const COUNT = ['no', 'one', 'two', 'three', 'four', 'five'];
export function shapeWords({ genus, components }) {
  const bodies = components === 1 ? 'one body' : `${COUNT[components] ?? components} bodies`;
  if (!genus) return bodies;
  const holes = genus === 1 ? 'a hole' : `${COUNT[genus] ?? genus} holes`;
  return components === 1 ? `with ${holes}` : `${bodies}, ${holes}`;
}

// Each alternative's words; a repeat of an earlier one's says that only the hidden contours
// differ (two captions alike would not tell the pictures apart).
export function alternativeWords(alternatives) {
  const seen = new Set();
  return alternatives.map((a) => {
    const words = shapeWords(a);
    const repeat = seen.has(words);
    seen.add(words);
    return repeat ? `${words}, other hidden contours` : words;
  });
}

// An SVG of one alternative's completed curves (drawing frame, y down), fitted into W x H.
export function thumbnail(curves) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const c of curves) for (const [x, y] of c.points) {
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  const s = Math.min((W - 2 * PAD) / Math.max(x1 - x0, 1e-9), (H - 2 * PAD) / Math.max(y1 - y0, 1e-9));
  const ox = (W - s * (x1 - x0)) / 2 - s * x0, oy = (H - s * (y1 - y0)) / 2 - s * y0;
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  svg.setAttribute('width', W);
  svg.setAttribute('height', H);
  for (const c of curves) {
    const n = c.points.length;
    const runs = { true: '', false: '' };
    for (let i = 0; i < n; i++) {
      const [ax, ay] = c.points[i], [bx, by] = c.points[(i + 1) % n];
      const start = i === 0 || c.visible[i - 1] !== c.visible[i];
      runs[c.visible[i]] += `${start ? 'M' : ''}${(ox + s * ax).toFixed(1)},${(oy + s * ay).toFixed(1)} L${(ox + s * bx).toFixed(1)},${(oy + s * by).toFixed(1)} `;
    }
    for (const visible of [true, false]) {
      if (!runs[visible]) continue;
      const p = document.createElementNS(SVG, 'path');
      p.setAttribute('d', runs[visible]);
      p.setAttribute('class', visible ? 'visible' : 'hidden');
      svg.append(p);
    }
  }
  return svg;
}

// Fills `container` with one button per alternative; `onPick(i)` when one is chosen.
export function showAlternatives(container, alternatives, selected, onPick) {
  const words = alternativeWords(alternatives);
  container.replaceChildren(...(alternatives.length > 1 ? alternatives : []).map((a, i) => {
    const b = document.createElement('button');
    b.className = 'alt' + (i === selected ? ' chosen' : '');
    b.title = `completion ${i + 1}: genus ${a.genus}, ${a.components} part(s), energy ${a.energy.toFixed(2)}`;
    b.setAttribute('aria-pressed', String(i === selected));
    const caption = document.createElement('span');
    caption.textContent = `${i + 1}: ${words[i]}`;
    b.append(thumbnail(a.overlay?.curves || []), caption);
    b.onclick = () => onPick(i);
    return b;
  }));
  container.hidden = alternatives.length <= 1;
}
