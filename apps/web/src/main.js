// SPDX-License-Identifier: GPL-3.0-or-later
// The page: wires the drawing model, the 2D canvas, the 3D view and the server together.
import { Requester, isAbort } from './api.js';
import { CanvasView } from './canvas-view.js';
import { download, parseSketchJson, readFile, sketchToSvg } from './files.js';
import { MeshView } from './mesh-view.js';
import { SketchModel } from './sketch-model.js';

const $ = (id) => document.getElementById(id);
const model = new SketchModel();
const canvasView = new CanvasView($('sketch'), model);
const meshView = new MeshView($('view3d'));
const requester = new Requester();
// Tags this page's requests so the server can cancel the work a newer drawing superseded.
const SESSION = Math.random().toString(36).slice(2, 12);

// What the page knows about the latest round (also read by the end-to-end test).
const state = { generation: 0, meshGeneration: 0, busy: false, report: null, overlay: null, error: null, alternatives: [] };
window.smoothsketch = { model, canvasView, meshView, state };

function params() {
  const p = { resolution: $('resolution').value, inflation: $('inflation').value, smoothing: $('smoothing').value,
              alternative: $('alternative').value || '0' };
  if ($('keep-orient').checked) p.orient = 'keep';
  return p;
}

function setStatus(text, working = false) {
  $('status').textContent = text;
  $('progress').hidden = !working;
  document.body.dataset.state = working ? 'working' : state.error ? 'error' : state.report ? 'ready' : 'idle';
}

function showError(e) {
  const info = e.info || { message: e.message };
  state.error = info;
  canvasView.errorStroke = Number.isInteger(info.stroke) ? info.stroke : -1;
  const box = $('error');
  box.textContent = info.message + (info.hint && !info.message.includes(info.hint) ? ` (${info.hint})` : '');
  box.hidden = false;
  canvasView.render();
}

function clearError() {
  state.error = null;
  canvasView.errorStroke = -1;
  $('error').hidden = true;
}

function showReport(r) {
  const pct = (v) => (v == null ? '–' : `${(100 * v).toFixed(2)}%`);
  const rows = [
    ['vertices', r.vertices], ['faces', r.faces], ['closed', r.closed ? 'yes' : 'no'], ['genus', r.genus],
    ['components', r.components], ['manifold', r.edge_manifold ? 'yes' : 'no'],
    ['T-junctions', r.tjunctions], ['cusps', r.cusps], ['panels', r.panels],
    ['silhouette IoU', r.fit ? r.fit.iou.toFixed(3) : '–'],
    ['contour distance mean', pct(r.fit?.drawing_to_mesh?.mean)], ['max', pct(r.fit?.drawing_to_mesh?.max)],
    ['self-intersections', r.fit ? (r.fit.self_intersections < 0 ? 'not tested' : r.fit.self_intersections) : '–'],
    ['depth/diagonal', r.fit ? r.fit.depth_to_diagonal.toFixed(2) : '–'],
    ['time', `${Math.round(r.total_ms)} ms (${Object.entries(r.stage_ms).map(([k, v]) => `${k} ${Math.round(v)}`).join(', ')})`],
  ];
  // The fit figures, also on the 3D view itself.
  const badge = $('fit-badge');
  badge.textContent = `${r.closed ? 'closed' : 'OPEN'} · genus ${r.genus}` + (r.fit
    ? ` · silhouette IoU ${r.fit.iou.toFixed(3)} · contour Δ max ${pct(r.fit.drawing_to_mesh?.max)}` : '');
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
  sel.replaceChildren(...(alts.length ? alts : [null]).map((a, i) => {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = a ? `${i + 1}: genus ${a.genus}, ${a.components} part(s), energy ${a.energy.toFixed(2)}` : 'best';
    return o;
  }));
  sel.value = Number(current) < Math.max(1, alts.length) ? current : '0';
}

// One round: complete and mesh the current drawing; a newer round aborts this one.
let debounce = null;
function schedule(delay = 350) {
  clearTimeout(debounce);
  debounce = setTimeout(run, delay);
}

async function run() {
  const generation = ++state.generation;
  const signal = requester.supersede();
  if (!model.strokes.length) {
    state.report = null;
    state.overlay = null;
    canvasView.overlay = null;
    meshView.clear();
    clearError();
    $('report').replaceChildren();
    $('fit-badge').hidden = true;
    setStatus('Draw a closed contour to begin.');
    canvasView.render();
    return;
  }
  const body = JSON.stringify(model.toJSON());
  const strokes = model.strokes;
  const started = performance.now();
  state.busy = true;
  setStatus('Completing and meshing…', true);
  const tick = setInterval(() => {
    if (generation === state.generation) setStatus(`Completing and meshing… ${((performance.now() - started) / 1000).toFixed(1)} s`, true);
  }, 200);
  const tagged = { ...params(), session: SESSION, seq: String(generation) };
  let completed = false;
  const completeRound = requester.complete(body, tagged, signal).then((c) => {
    if (generation !== state.generation) return;
    completed = true;
    state.overlay = c.overlay;
    canvasView.overlay = c.overlay;
    canvasView.reversed = new Set(c.reversed_strokes || []);
    setAlternatives(c.alternatives || []);
    canvasView.render();
  });
  const meshRound = requester.mesh(body, tagged, signal).then((m) => {
    if (generation !== state.generation) return;
    state.report = m.report;
    state.overlay = m.overlay;
    state.meshGeneration = generation;
    canvasView.overlay = m.overlay;
    canvasView.reversed = new Set(m.report.reversed_strokes || []);
    meshView.setMesh(m.mesh.vertices, m.mesh.faces, strokes);
    showReport(m.report);
    canvasView.render();
  });
  try {
    // Both settle before reporting, so a failed mesh still shows a successful completion.
    const [c, m] = await Promise.allSettled([completeRound, meshRound]);
    for (const r of [c, m]) if (r.status === 'rejected') throw r.reason;
    if (generation !== state.generation) return;
    clearError();
    setStatus(`Mesh ready: ${state.report.vertices} vertices, genus ${state.report.genus}, ${state.report.closed ? 'closed' : 'open'} (${Math.round(performance.now() - started)} ms)`);
  } catch (e) {
    if (isAbort(e) || generation !== state.generation) return;
    // Keep the drawing and the last good mesh; say what is wrong and where.
    state.report = null;
    meshView.clear();
    $('fit-badge').hidden = true;
    $('report').replaceChildren();
    if (!completed) canvasView.overlay = state.overlay = null; // else the hidden contours still hold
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

// --- editing -------------------------------------------------------------------------
model.onChange(() => {
  if (canvasView.selected >= model.strokes.length) canvasView.select(-1);
  // Rounds still in flight described the previous drawing: make them stale now, not only
  // when the debounced next round starts, so a late answer cannot paint an old overlay.
  ++state.generation;
  requester.supersede();
  canvasView.overlay = state.overlay = null; // it described the previous drawing
  canvasView.reversed = new Set();
  setAlternatives([]);        // so did the ranked completions
  clearError();
  if (model.strokes.length) setStatus('Waiting for the drawing to settle…');
  canvasView.render();
  schedule();
});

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
for (const id of ['resolution', 'inflation', 'smoothing']) {
  const input = $(id);
  input.addEventListener('input', () => { input.nextElementSibling.value = input.value; schedule(450); });
}
$('keep-orient').onchange = () => schedule(0);
$('alternative').onchange = () => schedule(0);
$('show-labels').onchange = (e) => { canvasView.showLabels = e.target.checked; canvasView.render(); };
$('show-contours').onchange = (e) => meshView.setShowContours(e.target.checked);
$('wireframe').onchange = (e) => meshView.setWireframe(e.target.checked);
$('reset-view').onclick = () => meshView.resetView();

// --- files ---------------------------------------------------------------------------
function loadStrokes(strokes) {
  model.load(strokes);
  canvasView.fit();
}

$('open').onchange = async (e) => {
  const file = e.target.files[0];
  e.target.value = '';
  if (!file) return;
  try {
    const text = await readFile(file);
    if (/\.svg$/i.test(file.name) || text.trimStart().startsWith('<')) {
      const sketch = await requester.convert(text, 'image/svg+xml'); // the library's SVG reader
      loadStrokes(parseSketchJson(JSON.stringify(sketch)));
    } else {
      loadStrokes(parseSketchJson(text));
    }
    setStatus(`Opened ${file.name}`);
  } catch (err) {
    showError({ info: { message: `${file.name}: ${err.info?.message || err.message}` } });
  }
};
$('save-json').onclick = () => download(new Blob([JSON.stringify(model.toJSON())], { type: 'application/json' }), 'sketch.json');
$('save-svg').onclick = () => download(new Blob([sketchToSvg(model.strokes)], { type: 'image/svg+xml' }), 'sketch.svg');

for (const b of document.querySelectorAll('button.export')) {
  b.onclick = async () => {
    const format = b.dataset.format;
    if (!model.strokes.length) return;
    setStatus(`Exporting ${format.toUpperCase()}…`, true);
    try {
      const { blob } = await requester.exportMesh(JSON.stringify(model.toJSON()), params(), format);
      download(blob, `smoothsketch.${format}`);
      setStatus(`Exported smoothsketch.${format} (${blob.size} bytes)`);
    } catch (err) {
      showError(err);
      setStatus('Export failed.');
    }
  };
}

// --- gallery -------------------------------------------------------------------------
fetch('examples/index.json').then((r) => r.json()).then((list) => {
  for (const ex of list) {
    const o = document.createElement('option');
    o.value = ex.file;
    o.textContent = `${ex.name} (${ex.strokes} stroke${ex.strokes === 1 ? '' : 's'})`;
    $('gallery').append(o);
  }
}).catch(() => {});
$('gallery').onchange = async (e) => {
  const file = e.target.value;
  if (!file) return;
  try {
    loadStrokes(parseSketchJson(await (await fetch(file)).text()));
  } catch (err) {
    showError({ info: { message: `${file}: ${err.message}` } });
  }
  e.target.value = '';
};
