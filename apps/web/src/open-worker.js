// SPDX-License-Identifier: GPL-3.0-or-later
// Reads, checks and thins an opened drawing off the page's thread: a file of 10^5-point
// strokes takes about a second to parse and thin, which would freeze drawing and the 3D view.
import { parseDrawingJson } from './files.js';
import { thinLongStrokes } from './sketch-model.js';

self.onmessage = async ({ data: file }) => {
  try {
    const { strokes, curves } = parseDrawingJson(await file.text());
    self.postMessage({ strokes: thinLongStrokes(strokes), curves });
  } catch (e) {
    self.postMessage({ error: e.message });
  }
};
