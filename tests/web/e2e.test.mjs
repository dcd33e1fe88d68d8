// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end: the real server, Debian's Chromium (headless, WebGL through SwiftShader) driven by
// playwright-core. Draws with the mouse, waits for the 3D view, checks the mesh report, the
// hidden-contour overlay and an exported GLB, and saves screenshots to build/e2e/.
import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { outDir, parseGlb, repo, requireWeb, startServer } from './harness.mjs';

const { chromium } = requireWeb('playwright-core');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const MESH_TIMEOUT = 120000;

let server, browser, page, profile;
const consoleErrors = [];

before(async () => {
  mkdirSync(outDir, { recursive: true });
  // A generous limit: the machine may be shared, and this test is about the app, not speed.
  server = await startServer(['--max-concurrent', '2', '--time-limit', '90']);
  profile = mkdtempSync(join(tmpdir(), 'smoothsketch-chromium-'));
  // A fresh, empty profile directory for every run (the toolchain notes' flags).
  browser = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--use-gl=angle',
      '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    viewport: { width: 1400, height: 860 },
    acceptDownloads: true,
  });
  page = browser.pages()[0] || await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  await page.goto(server.url + '/');
  await page.waitForFunction(() => window.smoothsketch && document.querySelector('#view3d canvas'));
});

after(async () => {
  await browser?.close();
  await server?.stop();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

// Replays a polyline as one mouse stroke, fitted into the drawing canvas.
async function drawWithMouse(points) {
  const box = await page.locator('#sketch').boundingBox();
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of points) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
  const s = 0.7 * Math.min(box.width / (x1 - x0), box.height / (y1 - y0));
  const map = ([x, y]) => [box.x + box.width / 2 + s * (x - (x0 + x1) / 2), box.y + box.height / 2 + s * (y - (y0 + y1) / 2)];
  const [sx, sy] = map(points[0]);
  await page.mouse.move(sx, sy);
  await page.mouse.down();
  for (const p of points.slice(1)) {
    const [x, y] = map(p);
    await page.mouse.move(x, y, { steps: 2 });
  }
  await page.mouse.up();
}

async function clearDrawing() {
  await page.click('#clear');
  await page.waitForFunction(() => window.smoothsketch.model.strokes.length === 0);
}

// Waits until a mesh newer than `since` arrived (or an error was shown): returns the state.
async function waitForMesh(since) {
  await page.waitForFunction((g) => {
    const s = window.smoothsketch.state;
    return !s.busy && s.generation > g && (s.meshGeneration === s.generation || s.error);
  }, since, { timeout: MESH_TIMEOUT });
  return page.evaluate(() => {
    const { state, meshView, canvasView } = window.smoothsketch;
    return { report: state.report, error: state.error, generation: state.generation, triangles: meshView.triangles,
             coverage: meshView.coverage(), overlayStats: canvasView.overlayStats, strokes: window.smoothsketch.model.strokes.length };
  });
}

const generation = () => page.evaluate(() => window.smoothsketch.state.generation);

function assertClosedMesh(r, genus) {
  assert.equal(r.error, null, `the page shows an error: ${r.error?.message}`);
  assert.ok(r.report, 'no mesh report arrived');
  assert.ok(r.report.vertices > 0, 'the mesh has no vertices');
  assert.ok(r.report.faces > 0, 'the mesh has no faces');
  assert.equal(r.report.closed, true, 'the mesh is not closed');
  assert.equal(r.report.genus, genus, `genus ${r.report.genus}, expected ${genus}`);
  assert.equal(r.report.components, 1);
  assert.ok(r.triangles > 0, 'WebGL drew no triangles');
  assert.ok(r.coverage > 0.02, `the 3D view is nearly empty (${(100 * r.coverage).toFixed(2)}% of pixels drawn)`);
}

async function exportGlb(name, report) {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: MESH_TIMEOUT }), page.click('button.export[data-format="glb"]')]);
  const path = join(outDir, name);
  await download.saveAs(path);
  const glb = parseGlb(new Uint8Array(readFileSync(path)));
  assert.equal(glb.vertexCount, report.vertices, 'GLB POSITION count differs from the report');
  assert.equal(glb.indexCount, 3 * report.faces, 'GLB index count differs from the report');
  assert.ok(glb.max[2] > glb.min[2], 'the GLB mesh is flat');
  return glb;
}

test('drawing tools: direction, T-junction snapping, flip, delete, undo/redo, save JSON', async () => {
  await clearDrawing();
  const ellipse = [];
  for (let i = 0; i <= 60; i++) { const t = (2 * Math.PI * i) / 60; ellipse.push([300 + 200 * Math.cos(t), 250 - 130 * Math.sin(t)]); }
  await drawWithMouse(ellipse);
  // An open stroke from inside that ends on the ellipse: a T-junction there, a cusp at its start.
  const box = await page.locator('#sketch').boundingBox();
  const onEllipse = await page.evaluate(() => {
    const { model, canvasView } = window.smoothsketch;
    const p = model.strokes[0].points[0]; // the rightmost point, in drawing units
    return canvasView.toScreen(p);
  });
  await page.mouse.move(box.x + onEllipse[0] - 120, box.y + onEllipse[1] - 90);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(box.x + onEllipse[0] - 120 + 6 * i, box.y + onEllipse[1] - 90 + 4.5 * i);
  await page.mouse.up();
  let s = await page.evaluate(() => ({ strokes: window.smoothsketch.model.strokes, ends: window.smoothsketch.canvasView.endpointStats }));
  assert.equal(s.strokes.length, 2);
  assert.equal(s.strokes[1].closed, false);
  assert.deepEqual(s.ends, { t: 1, cusp: 1 }, 'snapping feedback: expected one T-junction and one free end');
  await page.screenshot({ path: join(outDir, 'tools.png') });
  // Select the open stroke and flip it.
  const before = s.strokes[1].points;
  await page.click('#tool-select');
  const mid = before[Math.floor(before.length / 2)];
  const m = await page.evaluate((p) => window.smoothsketch.canvasView.toScreen(p), mid);
  await page.mouse.click(box.x + m[0], box.y + m[1]);
  assert.equal(await page.evaluate(() => window.smoothsketch.canvasView.selected), 1);
  await page.click('#flip');
  let after = await page.evaluate(() => window.smoothsketch.model.strokes[1].points);
  assert.deepEqual(after, [...before].reverse(), 'flip did not reverse the stroke');
  await page.click('#delete');
  assert.equal(await page.evaluate(() => window.smoothsketch.model.strokes.length), 1);
  await page.click('#undo');
  assert.equal(await page.evaluate(() => window.smoothsketch.model.strokes.length), 2);
  await page.click('#undo');
  after = await page.evaluate(() => window.smoothsketch.model.strokes[1].points);
  assert.deepEqual(after, before, 'undo did not restore the direction');
  await page.click('#redo');
  after = await page.evaluate(() => window.smoothsketch.model.strokes[1].points);
  assert.deepEqual(after, [...before].reverse(), 'redo did not re-apply the flip');
  await page.click('#tool-draw');
  // Save as JSON: the download is the drawing.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-json')]);
  const path = join(outDir, 'tools.sketch.json');
  await download.saveAs(path);
  const saved = JSON.parse(readFileSync(path, 'utf8'));
  assert.equal(saved.format, 'smoothsketch-strokes');
  assert.deepEqual(saved.strokes, await page.evaluate(() => window.smoothsketch.model.strokes));
  const [svg] = await Promise.all([page.waitForEvent('download'), page.click('#save-svg')]);
  await svg.saveAs(join(outDir, 'tools.sketch.svg'));
  assert.equal((readFileSync(join(outDir, 'tools.sketch.svg'), 'utf8').match(/<path /g) || []).length, 2);
  // Open the SVG again (read by the library's SVG reader through /api/sketch): same strokes.
  await clearDrawing();
  await page.setInputFiles('#open', join(outDir, 'tools.sketch.svg'));
  await page.waitForFunction(() => window.smoothsketch.model.strokes.length === 2 || window.smoothsketch.state.error);
  const reopened = await page.evaluate(() => window.smoothsketch.model.strokes);
  assert.equal(reopened.length, 2, 'the saved SVG did not open');
  reopened.forEach((st, i) => {
    assert.equal(st.closed, saved.strokes[i].closed);
    assert.equal(st.points.length, saved.strokes[i].points.length);
    st.points.forEach((p, k) => assert.ok(Math.hypot(p[0] - saved.strokes[i].points[k][0], p[1] - saved.strokes[i].points[k][1]) < 1e-6, `stroke ${i} point ${k} moved`));
  });
});

test('a closed contour drawn with the mouse becomes a closed genus-0 mesh', async () => {
  await clearDrawing();
  const g = await generation();
  // An ellipse, counter-clockwise on screen (the surface on the stroke's left).
  const pts = [];
  for (let i = 0; i <= 72; i++) { const t = (2 * Math.PI * i) / 72; pts.push([300 + 200 * Math.cos(t), 250 - 130 * Math.sin(t)]); }
  await drawWithMouse(pts);
  const strokes = await page.evaluate(() => window.smoothsketch.model.strokes);
  assert.equal(strokes.length, 1);
  assert.equal(strokes[0].closed, true, 'the stroke was not recognized as closed');
  const r = await waitForMesh(g);
  await page.screenshot({ path: join(outDir, 'closed-contour.png') });
  assertClosedMesh(r, 0);
  const glb = await exportGlb('closed-contour.glb', r.report);
  writeFileSync(join(outDir, 'closed-contour.report.json'), JSON.stringify(r.report, null, 1));
  // Orbit the 3D view and make sure it still shows the mesh.
  const view = await page.locator('#view3d').boundingBox();
  await page.mouse.move(view.x + view.width / 2, view.y + view.height / 2);
  await page.mouse.down();
  await page.mouse.move(view.x + view.width / 2 + 150, view.y + view.height / 2 + 40, { steps: 10 });
  await page.mouse.up();
  const orbited = await page.evaluate(() => window.smoothsketch.meshView.coverage());
  assert.ok(orbited > 0.02, 'the mesh vanished after orbiting');
  await page.screenshot({ path: join(outDir, 'closed-contour-orbit.png') });
  assert.ok(glb.bin.byteLength > 0);
});

test('a bean drawn with the mouse: hidden contour overlay, closed genus-0 mesh, GLB export', async () => {
  const bean = JSON.parse(readFileSync(join(repo, 'examples', 'bean.json'), 'utf8'));
  await clearDrawing();
  const g = await generation();
  await drawWithMouse(bean.strokes[0].points);
  const strokes = await page.evaluate(() => window.smoothsketch.model.strokes);
  assert.equal(strokes.length, 1);
  assert.equal(strokes[0].closed, false, 'the bean stroke must stay open (it ends in a T-junction)');
  const r = await waitForMesh(g);
  await page.screenshot({ path: join(outDir, 'bean.png') });
  assertClosedMesh(r, 0);
  assert.equal(r.report.tjunctions, 1, 'the bean has one T-junction');
  assert.equal(r.report.cusps, 1, 'the bean has one cusp');
  assert.ok(r.overlayStats.hiddenSegments > 0, 'no hidden contour was drawn on the canvas');
  assert.ok(r.overlayStats.labels > 0, 'no Huffman labels were drawn');
  await exportGlb('bean.glb', r.report);
  writeFileSync(join(outDir, 'bean.report.json'), JSON.stringify(r.report, null, 1));
});

test('an uncompletable drawing shows a readable error and the app stays usable', async () => {
  await clearDrawing();
  // The ellipse again, then a lone open stroke beside it... first the lone stroke alone.
  let g = await generation();
  await drawWithMouse([[100, 100], [160, 120], [220, 160], [260, 220], [280, 300]]);
  const r = await waitForMesh(g);
  assert.ok(r.error, 'a lone open stroke was meshed without complaint');
  const text = await page.locator('#error').innerText();
  assert.ok(await page.locator('#error').isVisible(), 'the error is not shown');
  assert.ok(text.length > 10, `the error message is not readable: "${text}"`);
  if (Number.isInteger(r.error.stroke)) assert.match(text, new RegExp(`stroke ${r.error.stroke}`), 'the message does not name the stroke');
  assert.ok(r.coverage < 0.01, 'the 3D view still shows a mesh after the error');
  await page.screenshot({ path: join(outDir, 'error.png') });
  // Still usable: undo the stroke, draw a circle, get a mesh.
  await page.click('#undo');
  g = await generation();
  const pts = [];
  for (let i = 0; i <= 48; i++) { const t = (2 * Math.PI * i) / 48; pts.push([200 + 100 * Math.cos(t), 200 - 100 * Math.sin(t)]); }
  await drawWithMouse(pts);
  const ok = await waitForMesh(g);
  assertClosedMesh(ok, 0);
  assert.equal(await page.locator('#error').isVisible(), false, 'the old error is still shown');
});

test('gallery examples: the page snapping feedback agrees with the T-junctions and cusps the server finds', async () => {
  for (const name of ['snake', 'leg_front', 'torus_swallowtail', 'torus_sphere', 'bean']) {
    const g = await generation();
    await page.selectOption('#gallery', `examples/${name}.json`);
    // The completion answer is enough here (it comes before the mesh); a newer load supersedes the mesh.
    await page.waitForFunction((gen) => {
      const s = window.smoothsketch.state;
      return s.generation > gen && (s.overlay || s.error);
    }, g, { timeout: MESH_TIMEOUT });
    const r = await page.evaluate(() => ({ error: window.smoothsketch.state.error, overlay: window.smoothsketch.state.overlay, page: window.smoothsketch.canvasView.endpointStats }));
    assert.equal(r.error, null, `${name}: ${r.error?.message}`);
    const server = { t: r.overlay.endpoints.filter((e) => e.kind === 'T').length, cusp: r.overlay.endpoints.filter((e) => e.kind === 'cusp').length };
    assert.deepEqual(r.page, server, `${name}: the page shows ${JSON.stringify(r.page)}, the server found ${JSON.stringify(server)}`);
    assert.ok(r.overlay.hidden_segments > 0, `${name}: no hidden contour`);
  }
  await page.screenshot({ path: join(outDir, 'gallery-bean.png') });
});

test('no page errors', () => {
  // The browser logs every 4xx API answer as a failed resource; those are expected here.
  assert.deepEqual(consoleErrors.filter((e) => !/Failed to load resource/.test(e)), []);
});
