// SPDX-License-Identifier: GPL-3.0-or-later
// The page: wires the drawing model, the 2D canvas, the 3D view and the server together.
import { alternativeWords, showAlternatives } from './alternatives-view.js';
import { Requester, isAbort } from './api.js';
import { CanvasView } from './canvas-view.js';
import { download, parseSketchJson, readFile, sketchToSvg } from './files.js';
import { MeshView } from './mesh-view.js';
import { completedJson } from './hidden-edit.js';
import { explain } from './plain-errors.js';
import { SketchModel } from './sketch-model.js';

const $ = (id) => document.getElementById(id);
const model = new SketchModel();
const canvasView = new CanvasView($('sketch'), model);
const meshView = new MeshView($('view3d'));
const requester = new Requester();
// The server's limits (from /api/health), checked before sending.
const server = { maxBodyBytes: Infinity };
fetch('api/health').then((r) => r.json()).then((h) => { if (h.max_body_bytes > 0) server.maxBodyBytes = h.max_body_bytes; }).catch(() => {});
// Tags this page's requests so the server can cancel the work a newer drawing superseded.
const SESSION = Math.random().toString(36).slice(2, 12);

// What the page knows about the latest round (also read by the end-to-end test).
// `edit`: hidden contours edited by hand ({strokes, curves, meshed}), meshed instead of the
// server's completion while the drawing is the one they were edited on.
const state = { generation: 0, meshGeneration: 0, busy: false, report: null, overlay: null, error: null, alternatives: [], edit: null };
let openedEdit = null; // the curves of a completed file being opened (see currentEdit)
window.smoothsketch = { model, canvasView, meshView, state };

// Previews mesh at most at this resolution (cost grows with its square); exports use the slider's.
const PREVIEW_RESOLUTION = 1;
function params(forExport = false) {
  const resolution = Number($('resolution').value);
  const p = { resolution: String(forExport ? resolution : Math.min(resolution, PREVIEW_RESOLUTION)),
              inflation: $('inflation').value, alternative: $('alternative').value || '0' };
  if (!$('auto-orient').checked) p.orient = 'keep';
  return p;
}

function setStatus(text, working = false) {
  $('status').textContent = text;
  $('progress').hidden = !working;
  document.body.dataset.state = working ? 'working' : state.error ? 'error' : state.report ? 'ready' : 'idle';
}

function showError(e) {
  const info = e.info || { message: e.message };
  const plain = explain(info, model.strokes);
  state.error = { ...info, plain };
  canvasView.errorStroke = plain.stroke;
  canvasView.errorPoint = plain.at;
  const box = $('error');
  const what = document.createElement('span');
  what.className = 'what';
  what.textContent = plain.text;
  box.replaceChildren(what);
  if (plain.remedy) {
    const remedy = document.createElement('span');
    remedy.className = 'remedy';
    remedy.textContent = ` ${plain.remedy}`;
    box.append(remedy);
  }
  box.hidden = false;
  canvasView.render();
}

function clearError() {
  state.error = null;
  canvasView.errorStroke = -1;
  canvasView.errorPoint = null;
  $('error').hidden = true;
}

function showReport(r) {
  const pct = (v) => (v == null ? '–' : `${(100 * v).toFixed(2)}%`);
  // The fit report of `mesh --report` (sections as `smoothsketch eval`), or {error} when not measured.
  const fit = r.fit && !r.fit.error ? r.fit : null;
  const pairs = fit?.self_intersections.intersecting_pairs;
  const rows = [
    ['vertices', r.vertices], ['faces', r.faces], ['closed', r.closed ? 'yes' : 'no'], ['genus', r.genus],
    ['components', r.components], ['manifold', r.edge_manifold ? 'yes' : 'no'],
    ['T-junctions', r.tjunctions], ['cusps', r.cusps], ['panels', r.panels],
    ['silhouette IoU', fit ? fit.silhouette.iou.toFixed(3) : '–'],
    ['contour distance mean', pct(fit?.contours.drawing_to_mesh.mean)], ['max', pct(fit?.contours.drawing_to_mesh.max)],
    ['self-intersections', fit ? (pairs < 0 ? 'not tested' : pairs) : '–'],
    ['depth/diagonal', fit ? (fit.quality.z_extent / fit.sketch_info.bbox_diagonal).toFixed(2) : '–'],
    ['time', `${Math.round(r.total_ms)} ms (${Object.entries(r.stage_ms).map(([k, v]) => `${k} ${Math.round(v)}`).join(', ')})`],
  ];
  // The fit figures, also on the 3D view itself.
  const badge = $('fit-badge');
  badge.textContent = `${r.closed ? 'closed' : 'OPEN'} · genus ${r.genus}` + (fit
    ? ` · silhouette IoU ${fit.silhouette.iou.toFixed(3)} · contour Δ max ${pct(fit.contours.drawing_to_mesh.max)}` : '');
  badge.hidden = false;
  const el = $('report');
  el.replaceChildren(...rows.map(([k, v]) => {
    const s = document.createElement('span');
    s.dataset.key = k;
    s.append(`${k} `);
    const b = document.createElement('b');
    b.textContent = String(v);
    s.append(b);
    return s;
  }));
}

function setAlternatives(alts) {
  const sel = $('alternative');
  const current = sel.value;
  state.alternatives = alts;
  const words = alternativeWords(alts);
  sel.replaceChildren(...(alts.length ? alts : [null]).map((a, i) => {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = a ? `${i + 1}: ${words[i]}` : 'best';
    if (a) o.title = `genus ${a.genus}, ${a.components} part(s), completion energy ${a.energy.toFixed(2)}`;
    return o;
  }));
  sel.value = Number(current) < Math.max(1, alts.length) ? current : '0';
  showAlternatives($('alternatives'), alts, Number(sel.value), (i) => {
    sel.value = String(i);
    sel.dispatchEvent(new Event('change'));
  });
}

// One round: complete and mesh the current drawing; a newer round aborts this one.
let debounce = null;
// A finished stroke is sent at once (a newer one supersedes it); sliders wait for the hand
// to settle.
function schedule(delay = 0) {
  clearTimeout(debounce);
  if (delay > 0) debounce = setTimeout(run, delay);
  else run(); // at once: the request goes out before the canvas is redrawn
}

async function run() {
  const generation = ++state.generation;
  const signal = requester.supersede();
  if (!model.strokes.length) {
    state.report = null;
    state.overlay = null;
    canvasView.overlay = null;
    meshView.clear();
    $('view-empty').hidden = false;
    document.body.classList.remove('stale');
    updateExport();
    clearError();
    $('report').replaceChildren();
    $('fit-badge').hidden = true;
    setStatus('Draw a closed contour to begin.');
    canvasView.render();
    return;
  }
  const strokes = model.strokes;
  const edit = currentEdit();
  const body = edit ? completedJson(meshedCurves(edit)) : JSON.stringify(model.toJSON());
  if (body.length > server.maxBodyBytes) {
    // Not sent: the server would refuse it after a long upload.
    showError({ info: { kind: 'too_large', message: `This drawing is ${(body.length / 1048576).toFixed(1)} MiB, larger than the server accepts (${(server.maxBodyBytes / 1048576).toFixed(3).replace(/\.?0+$/, '')} MiB).`, hint: 'Delete or simplify the longest strokes.' } });
    setStatus('The drawing is too large to send.');
    return;
  }
  const started = performance.now();
  state.busy = true;
  setStatus('Completing and meshing…', true);
  const tick = setInterval(() => {
    if (generation === state.generation) setStatus(`Completing and meshing… ${((performance.now() - started) / 1000).toFixed(1)} s`, true);
  }, 200);
  const tagged = { ...params(), session: SESSION, seq: String(generation) };
  let completed = !!edit; // an edited completion is complete already
  // The mesh first: it is the answer the user waits for.
  const meshRound = requester.mesh(body, tagged, signal).then((m) => {
    if (generation !== state.generation) return;
    state.report = m.report;
    state.meshGeneration = generation;
    if (edit) {
      // The server's relabeling of the edit (crossings, labels); the strokes' arrows stay as
      // the completion had them.
      const overlay = { ...m.overlay, strokes: state.overlay?.strokes ?? [] };
      state.edit = { strokes, curves: overlay.curves, meshed: meshedCurves(edit) };
      state.overlay = canvasView.overlay = overlay;
    } else {
      state.overlay = canvasView.overlay = m.overlay;
      canvasView.reversed = new Set(m.report.reversed_strokes || []);
    }
    meshView.setMesh(m.mesh.vertices, m.mesh.faces, strokes);
    $('view-empty').hidden = true;
    document.body.classList.remove('stale');
    showReport(m.report);
    updateExport();
    // Where the time went since the pen was lifted (marks set on the way: request sent, headers
    // in, reply parsed, handed to WebGL, the frame that draws it), for the end-to-end test.
    const released = canvasView.releasedAt;
    canvasView.releasedAt = null;
    const since = (name) => Math.round((performance.getEntriesByName(name).at(-1)?.startTime ?? NaN) - released);
    const timeline = released == null ? null : { request: since('mesh:request'), headers: since('mesh:headers'), parsed: since('mesh:parsed'), handed: Math.round(performance.now() - released) };
    meshView.afterDraw(() => {
      if (generation !== state.generation) return;
      state.drawnGeneration = generation;
      state.releaseTimeline = timeline;
      state.releaseToMeshMs = timeline ? (timeline.drawn = performance.now() - released) : null;
      // The frame after (software WebGL may still be rasterizing the one that drew the mesh).
      if (timeline) requestAnimationFrame(() => { timeline.nextFrame = Math.round(performance.now() - released); });
      performance.clearMarks();
    });
    // The fit figures follow on the same reply.
    m.rest.then(({ fit }) => {
      if (generation !== state.generation || state.report !== m.report) return;
      m.report.fit = fit;
      state.fitGeneration = generation;
      showReport(m.report);
    }).catch(() => {});
    canvasView.render();
  });
  const completeRound = edit ? Promise.resolve() : requester.complete(body, tagged, signal).then((c) => {
    if (generation !== state.generation) return;
    completed = true;
    state.completedGeneration = generation;
    state.overlay = c.overlay;
    canvasView.overlay = c.overlay;
    canvasView.reversed = new Set(c.reversed_strokes || []);
    setAlternatives(c.alternatives || []);
    canvasView.render();
  });
  try {
    // Both settle before reporting, so a failed mesh still shows a successful completion.
    const [c, m] = await Promise.allSettled([completeRound, meshRound]);
    for (const r of [c, m]) if (r.status === 'rejected') throw r.reason;
    if (generation !== state.generation) return;
    clearError();
    state.lastGoodEdit = state.edit;
    setStatus(`Mesh ready: ${state.report.vertices} vertices, genus ${state.report.genus}, ${state.report.closed ? 'closed' : 'open'} (${Math.round(performance.now() - started)} ms)`);
  } catch (e) {
    if (isAbort(e) || generation !== state.generation) return;
    if (edit && state.report) {
      // A refused edit: back to the last hidden contours that meshed (the mesh shown is theirs).
      state.edit = state.lastGoodEdit;
      $('reset-hidden').hidden = !state.edit;
      canvasView.overlay = state.overlay;
      showError(e);
      setStatus('That hidden contour was refused; the last good one is back.');
      return;
    }
    // Keep the drawing and the last good mesh (dimmed: it is an older drawing's); say what is
    // wrong and where.
    state.report = null;
    document.body.classList.add('stale');
    if (!completed) canvasView.overlay = state.overlay = null; // else the hidden contours still hold
    updateExport();
    showError(e);
    setStatus('The drawing could not be meshed.');
  } finally {
    clearInterval(tick);
    if (generation === state.generation) {
      state.busy = false;
      if (!state.error) setStatus($('status').textContent);
      else document.body.dataset.state = 'error';
    }
  }
}

// While the pen moves, the drawing with the stroke so far is completed now and then (one
// request at a time, the newest stroke), so the hidden contours follow the pen.
const live = { inFlight: false, pending: null, controller: null, refused: null };
window.smoothsketch.live = live;
canvasView.onLiveStroke = (stroke) => {
  live.pending = stroke;
  if (!live.inFlight) sendLive();
};
async function sendLive() {
  const stroke = live.pending;
  live.pending = null;
  if (!stroke || !canvasView.live) return;
  live.inFlight = true;
  live.controller = new AbortController();
  const body = JSON.stringify({ ...model.toJSON(), strokes: [...model.toJSON().strokes, stroke] });
  try {
    const c = await requester.completeOnce(body, params(), live.controller.signal);
    if (canvasView.live) {
      canvasView.liveOverlay = c.overlay;
      live.refused = null;
      setStatus('Drawing… the hidden contours follow the pen.');
      canvasView.render();
    }
  } catch (e) {
    // A drawing half drawn is often not completable yet (a stroke not yet at its T-junction):
    // hidden contours of an earlier pen position would no longer be true, so the finished
    // strokes' own are shown, and the status says why nothing follows the pen.
    if (canvasView.live && !isAbort(e) && e.info) {
      canvasView.liveOverlay = null;
      live.refused = explain(e.info, model.strokes).text;
      setStatus(`Drawing… no hidden contours for the drawing so far yet. ${live.refused}`);
      canvasView.render();
    }
  } finally {
    live.inFlight = false;
    if (live.pending && canvasView.live) setTimeout(sendLive, LIVE_INTERVAL_MS);
  }
}
const LIVE_INTERVAL_MS = 120;
function stopLive() {
  live.controller?.abort();
  live.pending = null;
  live.refused = null;
  canvasView.liveOverlay = null;
}

// --- editing -------------------------------------------------------------------------
model.onChange(() => {
  // A stroke just finished: its live completion stands in until the round's own arrives.
  const provisional = canvasView.liveOverlay && { ...canvasView.liveOverlay, provisional: true };
  stopLive();
  if (canvasView.selected >= model.strokes.length) canvasView.select(-1);
  // Rounds still in flight described the previous drawing: make them stale now, not only
  // when the debounced next round starts, so a late answer cannot paint an old overlay.
  ++state.generation;
  requester.supersede();
  state.overlay = null; // it described the previous drawing
  canvasView.overlay = provisional;
  canvasView.reversed = new Set();
  dropEdit();
  if (openedEdit) {
    // A file with edited hidden contours was opened: they belong to its strokes.
    state.edit = { strokes: model.strokes, curves: openedEdit };
    openedEdit = null;
    $('reset-hidden').hidden = false;
  }
  setAlternatives([]);        // so did the ranked completions
  state.report = null;
  updateExport();
  clearError();
  if (model.strokes.length) setStatus('Waiting for the drawing to settle…');
  schedule();
  canvasView.render();
});

// Hidden contours the user dragged (or a completed file brought, taken up by the load's change):
// meshed as edited until the drawing or the completion changes.
function currentEdit() { return state.edit && state.edit.strokes === model.strokes ? state.edit : null; }
// The curves the shown mesh was made from (`curves` are the server's relabeling of them, with
// crossings as points, which the handles drag): sent again, exported and saved.
function meshedCurves(edit) { return edit.meshed ?? edit.curves; }
function dropEdit() {
  state.edit = state.lastGoodEdit = null;
  $('reset-hidden').hidden = true;
}
canvasView.onHiddenEdit = (curves) => {
  state.edit = { strokes: model.strokes, curves };
  $('reset-hidden').hidden = false;
  schedule(0);
};
$('reset-hidden').onclick = () => { dropEdit(); schedule(0); };

function setTool(tool) {
  canvasView.tool = tool;
  $('tool-draw').classList.toggle('active', tool === 'draw');
  $('tool-select').classList.toggle('active', tool === 'select');
  if (tool === 'draw') canvasView.select(-1);
}
canvasView.onSelect = (i) => { $('flip').disabled = $('delete').disabled = i < 0; };
$('tool-draw').onclick = () => setTool('draw');
$('tool-select').onclick = () => setTool('select');
$('flip').onclick = () => canvasView.selected >= 0 && model.flip(canvasView.selected);
$('delete').onclick = () => { if (canvasView.selected >= 0) { model.remove(canvasView.selected); canvasView.select(-1); } };
$('undo').onclick = () => model.undo();
$('redo').onclick = () => model.redo();
$('clear').onclick = () => model.clear();
window.addEventListener('keydown', (e) => {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
  const mod = e.ctrlKey || e.metaKey;
  if (mod && e.key.toLowerCase() === 'z') { e.preventDefault(); e.shiftKey ? model.redo() : model.undo(); }
  else if (mod && e.key.toLowerCase() === 'y') { e.preventDefault(); model.redo(); }
  else if ((e.key === 'Delete' || e.key === 'Backspace') && canvasView.selected >= 0) $('delete').click();
  else if (e.key === 'f' && canvasView.selected >= 0) $('flip').click();
});

// --- parameters ----------------------------------------------------------------------
for (const id of ['resolution', 'inflation']) {
  const input = $(id);
  input.addEventListener('input', () => { input.nextElementSibling.value = input.value; schedule(250); });
}
$('auto-orient').onchange = () => { dropEdit(); schedule(0); };
$('alternative').onchange = () => {
  dropEdit();
  for (const [i, b] of [...$('alternatives').children].entries()) {
    b.classList.toggle('chosen', String(i) === $('alternative').value);
    b.setAttribute('aria-pressed', String(String(i) === $('alternative').value));
  }
  schedule(0);
};
$('show-labels').onchange = (e) => { canvasView.showLabels = e.target.checked; canvasView.render(); };
$('show-contours').onchange = (e) => meshView.setShowContours(e.target.checked);
$('wireframe').onchange = (e) => meshView.setWireframe(e.target.checked);
$('reset-view').onclick = () => meshView.resetView();

// The loaded example or file stays named (and the example chosen in the gallery) until the
// drawing is edited.
let named = null;
function nameDrawing(name, exampleFile = '') {
  named = { strokes: model.strokes };
  $('gallery').value = exampleFile;
  $('drawing-name').textContent = name;
}
model.onChange(() => {
  if (named && model.strokes === named.strokes) return;
  named = null;
  $('gallery').value = '';
  $('drawing-name').textContent = model.strokes.length ? 'your drawing' : '';
});

// Export needs a mesh of the current drawing.
function updateExport() {
  const ready = !!state.report && model.strokes.length > 0;
  for (const b of document.querySelectorAll('button.export')) b.disabled = !ready;
}

// --- files ---------------------------------------------------------------------------
function loadStrokes(strokes, curves = null) {
  openedEdit = curves;
  model.load(strokes);
  openedEdit = null;
  canvasView.fit();
}

// A JSON drawing, parsed and thinned on a worker thread.
function readInWorker(file) {
  return new Promise((resolve, reject) => {
    const worker = new Worker('open-worker.js', { type: 'module' });
    worker.onmessage = ({ data }) => {
      worker.terminate();
      if (data.error) reject(new Error(data.error)); else resolve(data);
    };
    worker.onerror = (e) => { worker.terminate(); reject(new Error(e.message || 'could not read the file')); };
    worker.postMessage(file);
  });
}

$('open-button').onclick = () => $('open').click();
$('open').onchange = async (e) => {
  const file = e.target.files[0];
  e.target.value = '';
  if (!file) return;
  try {
    const svg = /\.svg$/i.test(file.name) || /^\s*</.test(await file.slice(0, 256).text());
    if (svg) {
      const text = await readFile(file);
      const sketch = await requester.convert(text, 'image/svg+xml'); // the library's SVG reader
      loadStrokes(parseSketchJson(JSON.stringify(sketch)));
    } else {
      const { strokes, curves } = await readInWorker(file);
      loadStrokes(strokes, curves);
    }
    setStatus(`Opened ${file.name}`);
    nameDrawing(file.name);
  } catch (err) {
    showError({ info: { message: `${file.name}: ${err.info?.message || err.message}` } });
  }
};
// With edited hidden contours the completed drawing is saved (what `mesh FILE` and the page's
// Open read back), the strokes with it.
$('save-json').onclick = () => {
  const edit = currentEdit();
  const text = edit ? completedJson(meshedCurves(edit), model.toJSON().strokes) : JSON.stringify(model.toJSON());
  download(new Blob([text], { type: 'application/json' }), edit ? 'sketch.completed.json' : 'sketch.json');
};
$('save-svg').onclick = () => download(new Blob([sketchToSvg(model.strokes)], { type: 'image/svg+xml' }), 'sketch.svg');

for (const b of document.querySelectorAll('button.export')) {
  b.onclick = async () => {
    const format = b.dataset.format;
    if (!model.strokes.length) return;
    setStatus(`Exporting ${format.toUpperCase()}…`, true);
    try {
      const edit = currentEdit();
      const body = edit ? completedJson(meshedCurves(edit)) : JSON.stringify(model.toJSON());
      const { blob } = await requester.exportMesh(body, params(true), format);
      download(blob, `smoothsketch.${format}`);
      setStatus(`Exported smoothsketch.${format} (${blob.size} bytes)`);
    } catch (err) {
      showError(err);
      setStatus('Export failed.');
    }
  };
}

// --- gallery -------------------------------------------------------------------------
async function loadExample(file, name) {
  try {
    loadStrokes(parseSketchJson(await (await fetch(file)).text()));
    nameDrawing(name, file);
  } catch (err) {
    showError({ info: { message: `${file}: ${err.message}` } });
  }
}
const START_EXAMPLE = 'bean';
fetch('examples/index.json').then((r) => r.json()).then((list) => {
  for (const ex of list) {
    const o = document.createElement('option');
    o.value = ex.file;
    o.textContent = `${ex.name} (${ex.strokes} stroke${ex.strokes === 1 ? '' : 's'})`;
    $('gallery').append(o);
  }
  // Something to look at and turn around from the start, unless the user already drew.
  const start = list.find((e) => e.name === START_EXAMPLE) || list[0];
  if (start && !model.strokes.length && !new URLSearchParams(location.search).has('empty')) loadExample(start.file, start.name);
}).catch(() => {});
$('gallery').onchange = (e) => {
  const file = e.target.value;
  if (file) loadExample(file, e.target.selectedOptions[0].textContent.replace(/ \(.*$/, ''));
};
