// SPDX-License-Identifier: GPL-3.0-or-later
// The server's errors in the page's words: what is wrong, what to do about it (the page's own
// controls, not the command line's flags), and where (a stroke and a point in drawing units).

const PLACE = /(?:near|at) \((-?[\d.]+(?:e[+-]?\d+)?), (-?[\d.]+(?:e[+-]?\d+)?)\)/;

// [pattern on the server's message, what is wrong, what to do]
const RULES = [
  [/hidden contour of curve \d+/,
    'A hidden contour cannot go there: it would leave the surface, or cross a visible stroke in a way no surface can.',
    'Keep it inside the shape, behind the strokes it passes under. The last hidden contour that worked is back.'],
  [/zero-length segment/,
    'Two neighbouring points of a contour lie on top of each other.',
    'Move the hidden contour a little further (the last one that worked is back), or drop the repeated point from the file.'],
  [/larger than this server accepts/, (m) => m, 'Delete or simplify the longest strokes (long strokes from files are thinned when opened).'],
  [/runs clockwise|outermost contour runs clockwise/,
    'This outline runs clockwise, so the surface would lie outside it.',
    'Tick “draw in any direction”, or select the stroke and press Flip (F).'],
  [/lone open stroke/,
    'This stroke is open at both ends and touches nothing, so no surface can end there.',
    'End it near its own start to close it, or end it on another stroke (a T-junction).'],
  [/cusp in the outer region/,
    'This stroke stops in empty space outside the shape, where its hidden part would have nothing to hide behind.',
    'End it on another stroke (it turns green), or keep the free end inside the shape.'],
  [/cusp inside a hole/,
    'This stroke stops inside a hole, where there is no surface for its hidden part.',
    'End it on the hole’s outline, or move the free end out of the hole.'],
  [/criterion b|as many of one as of the other/,
    'The open strokes here cannot be joined up behind the surface: each hidden contour runs from the end of one stroke to the start of another, and this region has more of one than the other.',
    'Select the highlighted stroke and press Flip (F), or draw the outline as one closed stroke and the fold as a stroke that ends on it.'],
  [/stem lies on the left/,
    'This stroke ends on another one from the inside of the shape, so it cannot pass behind it there.',
    'For a fold, draw the outline and the fold as one stroke that runs on into the fold, or stop the fold just short of the outline.'],
  [/overlaps (?:stroke|itself)/,
    'Two stretches of stroke run along each other here.',
    'Delete or redraw one of them so that strokes only touch where one ends on another.'],
  [/crosses itself/,
    'This stroke crosses itself.',
    'Split it where it passes behind itself: stop the stroke there and start a new one.'],
  [/(crosses|touches) stroke \d+ without a T-junction/,
    'These strokes cross. Visible contours only meet where one ends on the other (a T-junction).',
    'Stop the stroke that passes behind where it meets the other, and start it again beyond.'],
  [/two strokes end at the same point/,
    'Two strokes end at the same point of this stroke.',
    'Move one of the ends a little along the stroke.'],
  [/too short for its T-junction/,
    'This stroke is too short to end on another one.',
    'Draw it longer, or delete it.'],
  [/time limit|took longer|deadline/i,
    'This drawing took longer to mesh than the server allows.',
    'Lower Resolution, or simplify the drawing.'],
  [/triangles, more than the limit/,
    'The mesh would be larger than the server allows.',
    'Lower Resolution.'],
  [/no consistent completion/,
    'No way to complete the hidden contours of this drawing was found.',
    'Check that every open stroke ends on another stroke or in a place the surface could fold away.'],
];

// info: the server's {kind, message, what, hint, stroke, point}. Returns
// {text, remedy, stroke, at: [x, y] | null}.
export function explain(info, strokes = []) {
  const message = String(info.message || '');
  const stroke = Number.isInteger(info.stroke) ? info.stroke : -1;
  let at = null;
  const place = PLACE.exec(message);
  if (place) at = [Number(place[1]), Number(place[2])];
  else if (stroke >= 0 && Number.isInteger(info.point)) at = strokes[stroke]?.points[info.point] ?? null;
  for (const [pattern, text, remedy] of RULES)
    if (pattern.test(message)) return { text: typeof text === 'function' ? capitalize(text(message)) : text, remedy, stroke, at };
  // Otherwise the server's own words, without references meant for the command line.
  const text = String(info.what || message).replace(/\s*\((?:paper|hint)[^)]*\)/g, '').replace(PLACE, '').trim();
  const remedy = String(info.hint || '').replace(/--[a-z-]+(?: auto)?/g, (flag) => FLAG_WORDS[flag] || 'the settings');
  return { text: capitalize(text), remedy: capitalize(remedy), stroke, at };
}

const FLAG_WORDS = { '--orient auto': '“draw in any direction”', '--resolution': 'Resolution' };

function capitalize(s) { return s ? s[0].toUpperCase() + s.slice(1) : s; }
