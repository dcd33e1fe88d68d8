// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON API of `smoothsketch serve` against the real binary on a loopback port: success,
// malformed input, oversized bodies, an uncompletable drawing, bounded concurrency, static files.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { request } from 'node:http';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { parseGlb, repo, startServer } from './harness.mjs';

const MAX_BODY_MB = 1;
const MAX_CONCURRENT = 2;
let server;
const example = (name) => readFileSync(join(repo, 'examples', `${name}.json`), 'utf8');

before(async () => {
  server = await startServer(['--max-body-mb', String(MAX_BODY_MB), '--max-concurrent', String(MAX_CONCURRENT), '--time-limit', '20']);
});
after(async () => {
  const exit = await server?.stop();
  // SIGTERM is a clean stop: the server leaves with status 0.
  assert.equal(exit.code, 0, `server exit ${JSON.stringify(exit)}; stderr: ${server.stderr}`);
});

// Raw HTTP (node:http) so an early answer to a large upload is still read.
function post(path, body, headers = {}) {
  return new Promise((resolve, reject) => {
    const req = request(server.url + path, { method: 'POST', headers: { 'Content-Type': 'application/json', 'Content-Length': Buffer.byteLength(body), ...headers } }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => {
        const buf = Buffer.concat(chunks);
        let json = null;
        try { json = JSON.parse(buf.toString('utf8')); } catch { /* binary or text reply */ }
        resolve({ status: res.statusCode, headers: res.headers, buf, json });
      });
    });
    req.on('error', reject);
    req.end(body);
  });
}

function assertJsonError(r, statuses, kind) {
  assert.ok(statuses.includes(r.status), `status ${r.status}, expected one of ${statuses}`);
  assert.match(r.headers['content-type'], /^application\/json/);
  assert.ok(r.json?.error, 'no JSON error body');
  assert.equal(typeof r.json.error.message, 'string');
  assert.ok(r.json.error.message.length > 5, 'empty error message');
  if (kind) assert.equal(r.json.error.kind, kind);
  return r.json.error;
}

test('mesh: a circle gives a closed genus-0 mesh with a report and an overlay', async () => {
  const r = await post('/api/mesh', example('circle'));
  assert.equal(r.status, 200, JSON.stringify(r.json?.error));
  const { mesh, report, overlay } = r.json;
  assert.ok(report.vertices > 0);
  assert.equal(mesh.vertices.length, 3 * report.vertices);
  assert.equal(mesh.faces.length, 3 * report.faces);
  assert.ok(mesh.faces.every((i) => Number.isInteger(i) && i >= 0 && i < report.vertices), 'face index out of range');
  assert.equal(report.closed, true);
  assert.equal(report.genus, 0);
  assert.equal(report.components, 1);
  assert.ok(report.stage_ms.prepare >= 0 && report.stage_ms.surface >= 0);
  assert.equal(overlay.frame, 'drawing');
  assert.equal(overlay.curves.length, 1);
  assert.equal(overlay.hidden_segments, 0, 'a circle has no hidden contour');
  // Output frame (x, -y_screen, z): the mesh spans the drawn circle (center 300,240, r 140).
  const xs = mesh.vertices.filter((_, i) => i % 3 === 0), ys = mesh.vertices.filter((_, i) => i % 3 === 1);
  const span = (a) => Math.max(...a) - Math.min(...a);
  const circle = JSON.parse(example('circle')).strokes[0].points;
  const drawn = span(circle.map((p) => p[0]));
  assert.ok(Math.abs(span(xs) - drawn) < 0.1 * drawn, `mesh x span ${span(xs)} vs drawing ${drawn}`);
  const cy = (Math.max(...ys) + Math.min(...ys)) / 2, dcy = (Math.max(...circle.map((p) => p[1])) + Math.min(...circle.map((p) => p[1]))) / 2;
  assert.ok(Math.abs(cy + dcy) < 0.05 * drawn, `mesh y center ${cy} is not at -${dcy}`);
  // The fit figures (the library's fit report).
  assert.ok(report.fit, 'no fit figures');
  assert.ok(report.fit.silhouette.iou > 0.95, `silhouette IoU ${report.fit.silhouette.iou}`);
  assert.ok(report.fit.contours.drawing_to_mesh.max < 0.02, `contour distance ${JSON.stringify(report.fit.contours.drawing_to_mesh)}`);
  assert.equal(report.fit.self_intersections.intersecting_pairs, 0);
});

test('mesh: fit=after sends the mesh first, then the fit figures, as two JSON lines', async () => {
  const r = await post('/api/mesh?fit=after&resolution=0.5', example('circle'));
  assert.equal(r.status, 200);
  assert.match(r.headers['content-type'], /^application\/x-ndjson/);
  const lines = r.buf.toString('utf8').trim().split('\n').map((l) => JSON.parse(l));
  assert.equal(lines.length, 2);
  assert.ok(lines[0].mesh.faces.length > 0);
  assert.equal(lines[0].report.fit, undefined, 'the first line already has the fit figures');
  assert.ok(lines[1].fit.silhouette.iou > 0.95, `fit ${JSON.stringify(lines[1].fit)}`);
  const none = await post('/api/mesh?fit=none&resolution=0.5', example('circle'));
  assert.equal(none.json.report.fit, undefined);
  assertJsonError(await post('/api/mesh?fit=later', example('circle')), [400], 'bad_parameter');
});

test('mesh=base64: the same mesh as float32 and uint32 arrays, in far fewer bytes', async () => {
  const body = example('circle');
  const numbers = await post('/api/mesh?resolution=0.5&fit=none', body);
  const packed = await post('/api/mesh?resolution=0.5&fit=none&mesh=base64', body);
  assert.equal(packed.status, 200);
  assert.equal(packed.json.mesh.encoding, 'base64-le');
  const f32 = Buffer.from(packed.json.mesh.vertices, 'base64');
  const u32 = Buffer.from(packed.json.mesh.faces, 'base64');
  const vertices = Array.from({ length: f32.length / 4 }, (_, i) => f32.readFloatLE(4 * i));
  const faces = Array.from({ length: u32.length / 4 }, (_, i) => u32.readUInt32LE(4 * i));
  assert.deepEqual(faces, numbers.json.mesh.faces);
  assert.equal(vertices.length, numbers.json.mesh.vertices.length);
  for (let i = 0; i < vertices.length; i++) assert.ok(Math.abs(vertices[i] - numbers.json.mesh.vertices[i]) <= 1e-6 * Math.max(1, Math.abs(vertices[i])));
  assert.ok(packed.buf.length < 0.75 * numbers.buf.length, `${packed.buf.length} bytes vs ${numbers.buf.length}`);
  const bad = await post('/api/mesh?mesh=binary', body);
  assertJsonError(bad, [400], 'bad_parameter');
});

test('mesh: the fit figures are of the drawing as used (orient=auto re-orients a clockwise circle)', async () => {
  const circle = JSON.parse(example('circle'));
  circle.strokes[0].points.reverse();
  const r = await post('/api/mesh?orient=auto&resolution=0.5', JSON.stringify(circle));
  assert.equal(r.status, 200, JSON.stringify(r.json?.error));
  assert.ok(r.json.report.fit.silhouette.iou > 0.95, `silhouette IoU ${r.json.report.fit.silhouette.iou}`);
  // The overlay names the strokes as used, so the page can draw the direction used.
  const used = r.json.overlay.strokes;
  assert.equal(used.length, 1);
  assert.equal(used[0].source, 0);
  const area = (pts) => pts.reduce((a, p, i) => { const q = pts[(i + 1) % pts.length]; return a + p[0] * q[1] - q[0] * p[1]; }, 0);
  assert.ok(Math.sign(area(used[0].points)) !== Math.sign(area(circle.strokes[0].points)), 'the stroke as used is not reversed');
});

test("the page's Inflation range: depth grows with it, and no value degenerates", async (t) => {
  const html = readFileSync(join(repo, 'apps', 'web', 'src', 'index.html'), 'utf8');
  const slider = /<input id="inflation"[^>]*>/.exec(html)[0];
  const [lo, hi] = ['min', 'max'].map((k) => Number(new RegExp(`${k}="([^"]+)"`).exec(slider)[1]));
  assert.doesNotMatch(html, /id="smoothing"/, 'a Smoothing slider without visible effect');
  for (const name of ['circle', 'bean']) {
    const depths = [];
    for (const v of [lo, lo + 0.1, (lo + hi) / 2, hi]) {
      const r = await post(`/api/mesh?resolution=0.5&inflation=${v}`, example(name));
      assert.equal(r.status, 200, JSON.stringify(r.json?.error));
      assert.equal(r.json.report.fit.self_intersections.intersecting_pairs, 0, `${name} at inflation ${v} intersects itself`);
      depths.push(r.json.report.fit.quality.z_extent / r.json.report.fit.sketch_info.bbox_diagonal);
    }
    t.diagnostic(`${name}: depth/diagonal ${depths.map((d) => d.toFixed(3)).join(' < ')} over inflation ${lo}..${hi}`);
    for (let i = 1; i < depths.length; i++) assert.ok(depths[i] > depths[i - 1], `${name}: depth ${depths} not increasing`);
    assert.ok(depths[0] > 0.1, `${name}: flat at inflation ${lo}`);
  }
});

test('mesh: GLB, OBJ, PLY, STL downloads', async () => {
  const g = await post('/api/mesh?format=glb&resolution=0.25', example('circle'));
  assert.equal(g.status, 200);
  assert.equal(g.headers['content-type'], 'model/gltf-binary');
  const report = JSON.parse(g.headers['x-smoothsketch-report']);
  const glb = parseGlb(new Uint8Array(g.buf));
  assert.equal(glb.vertexCount, report.vertices);
  assert.equal(glb.indexCount, 3 * report.faces);
  // Normals (unit, pointing away from the centre of the circle's sphere) and a plain material.
  const prim = glb.json.meshes[0].primitives[0];
  assert.ok(Number.isInteger(prim.attributes.NORMAL), 'the GLB has no normals');
  const na = glb.json.accessors[prim.attributes.NORMAL], pa = glb.json.accessors[prim.attributes.POSITION];
  assert.equal(na.count, report.vertices);
  const floats = (a) => new Float32Array(glb.bin.buffer.slice(glb.bin.byteOffset + (glb.json.bufferViews[a.bufferView].byteOffset || 0), glb.bin.byteOffset + (glb.json.bufferViews[a.bufferView].byteOffset || 0) + 12 * a.count));
  const n = floats(na), p = floats(pa);
  const centre = [0, 1, 2].map((k) => (pa.min[k] + pa.max[k]) / 2);
  let outward = 0;
  for (let i = 0; i < na.count; i++) {
    assert.ok(Math.abs(Math.hypot(n[3 * i], n[3 * i + 1], n[3 * i + 2]) - 1) < 1e-4, `normal ${i} is not unit`);
    if ((p[3 * i] - centre[0]) * n[3 * i] + (p[3 * i + 1] - centre[1]) * n[3 * i + 1] + (p[3 * i + 2] - centre[2]) * n[3 * i + 2] > 0) outward++;
  }
  assert.ok(outward > 0.95 * na.count, `only ${outward} of ${na.count} normals point outward`);
  const material = glb.json.materials?.[prim.material];
  assert.ok(material, 'the GLB has no material');
  assert.equal(material.pbrMetallicRoughness.metallicFactor, 0, 'the material is metal');
  const obj = await post('/api/mesh?format=obj&resolution=0.25', example('circle'));
  assert.equal(obj.status, 200);
  const text = obj.buf.toString('utf8');
  assert.equal((text.match(/^v /gm) || []).length, report.vertices);
  assert.equal((text.match(/^f /gm) || []).length, report.faces);
  assert.equal((text.match(/^vn /gm) || []).length, report.vertices, 'the OBJ has no normals');
  assert.match(text, /^f (\d+)\/\/\1 (\d+)\/\/\2 (\d+)\/\/\3$/m, 'faces do not refer to the normals');
  const ply = await post('/api/mesh?format=ply&resolution=0.25', example('circle'));
  assert.match(ply.buf.subarray(0, 200).toString('latin1'), new RegExp(`element vertex ${report.vertices}\\n`));
  const stl = await post('/api/mesh?format=stl&resolution=0.25', example('circle'));
  assert.equal(stl.buf.length, 84 + 50 * report.faces);
});

test('malformed JSON is a 400 JSON error', async () => {
  const e = assertJsonError(await post('/api/mesh', '{"format": "smoothsketch-strokes", "strokes": [[1, 2'), [400], 'invalid_input');
  if (e.stroke !== null) assert.match(e.message, new RegExp(`stroke ${e.stroke}`));
  assertJsonError(await post('/api/complete', 'not json at all'), [400], 'invalid_input');
  assertJsonError(await post('/api/mesh', ''), [400], 'invalid_input');
});

test('coordinates near 1e308 are a 422 limit naming stroke and point; the server stays up', async () => {
  const huge = readFileSync(join(repo, 'tests', 'data', 'extreme', 'circle-near-1e308.json'), 'utf8');
  const err = assertJsonError(await post('/api/mesh', huge), [422], 'limit');
  assert.match(err.message, /coordinate is too large/);
  assert.equal(err.stroke, 0);
  assert.equal(err.point, 0);
  assert.equal((await post('/api/mesh?resolution=0.25', example('circle'))).status, 200);
});

test('a bad parameter is a 400 that names it', async () => {
  const e = assertJsonError(await post('/api/mesh?resolution=abc', example('circle')), [400], 'bad_parameter');
  assert.match(e.message, /resolution/);
  const f = assertJsonError(await post('/api/mesh?format=dwg', example('circle')), [400], 'bad_parameter');
  assert.match(f.message, /format/);
  assertJsonError(await post('/api/mesh?resolution=1000', example('circle')), [400], 'bad_parameter');
});

test('an oversized body is a 413 JSON error', async () => {
  // A syntactically valid sketch just over the limit.
  const pts = [];
  while (pts.length * 24 < MAX_BODY_MB * (1 << 20) * 1.2) pts.push([100 + pts.length * 1e-3, 200.123456]);
  const body = JSON.stringify({ format: 'smoothsketch-strokes', version: 1, strokes: [{ points: pts, closed: true }] });
  assert.ok(body.length > MAX_BODY_MB * (1 << 20));
  const r = await post('/api/mesh', body);
  const e = assertJsonError(r, [413], 'too_large');
  assert.match(e.message, new RegExp(`${MAX_BODY_MB} MiB`), 'the limit is not named');
  assert.match(e.hint, /fewer points/);
});

test('an uncompletable drawing (a lone open stroke) is a 4xx JSON error naming the stroke', async () => {
  const lone = { format: 'smoothsketch-strokes', version: 1, strokes: [{ points: [[100, 100], [150, 110], [200, 140], [240, 190], [260, 250]], closed: false }] };
  for (const path of ['/api/mesh', '/api/complete']) {
    const e = assertJsonError(await post(path, JSON.stringify(lone)), [422], 'not_completable');
    if (e.stroke !== null) assert.match(e.message, new RegExp(`stroke ${e.stroke}`));
  }
});

test('concurrent requests are bounded; extra ones get 503 busy; the server survives', async (t) => {
  // Coarse meshes: each still takes long enough (hundreds of ms) for a burst to overlap.
  const body = example('torus_front');
  const N = 8;
  const replies = await Promise.all(Array.from({ length: N }, () => post('/api/mesh?resolution=0.25', body)));
  const statuses = replies.map((r) => r.status);
  for (const r of replies) {
    if (r.status === 503) {
      assert.equal(r.json.error.kind, 'busy');
      assert.equal(r.headers['retry-after'], '1');
    } else {
      assert.ok(r.status === 200 || (r.status >= 400 && r.status < 500), `unexpected status ${r.status}`);
      if (r.status !== 200) assert.ok(r.json?.error, 'a failure without a JSON error');
    }
  }
  const health = await (await fetch(server.url + '/api/health')).json();
  t.diagnostic(`statuses ${statuses.join(' ')}; peak in flight ${health.peak_in_flight}`);
  assert.ok(health.peak_in_flight <= MAX_CONCURRENT, `peak ${health.peak_in_flight} > ${MAX_CONCURRENT}`);
  assert.equal(health.in_flight, 0);
  // Completion has its own bounded pool: a burst of meshes does not block it, and it is bounded too.
  const completes = await Promise.all(Array.from({ length: 12 }, () => post('/api/complete', body)));
  const health2 = await (await fetch(server.url + '/api/health')).json();
  assert.ok(health2.complete_peak_in_flight <= Math.max(4, 2 * MAX_CONCURRENT));
  for (const r of completes) assert.ok(r.status === 200 || (r.status === 503 && r.json.error.kind === 'busy'), `complete: ${r.status}`);
  // When the work was slow enough to overlap (the real pipeline), the bound was reached and
  // the surplus was refused rather than queued.
  if (health.peak_in_flight === MAX_CONCURRENT && statuses.some((s) => s === 200)) {
    const slowest = Math.max(...replies.map((r) => (r.json?.report?.total_ms ?? 0)));
    if (slowest > 200) assert.ok(statuses.includes(503), `no request was refused: ${statuses}`);
  }
  // Still answering normally afterwards.
  const again = await post('/api/complete', example('circle'));
  assert.equal(again.status, 200, `after the burst: ${again.status}`);
});

// Resident memory of the server process (Linux /proc), MiB.
function rssMiB(pid) {
  const m = /VmRSS:\s+(\d+) kB/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'));
  return m ? Number(m[1]) / 1024 : NaN;
}

const RSS_BOUND_MIB = 200;
test(`100 concurrent clients are each answered, 200 or 503 with Retry-After; the server stays under ${RSS_BOUND_MIB} MiB`, async (t) => {
  const body = example('torus_front');
  const before = rssMiB(server.child.pid);
  let peak = before;
  const sampler = setInterval(() => { peak = Math.max(peak, rssMiB(server.child.pid)); }, 10);
  const started = Date.now();
  const replies = await Promise.all(Array.from({ length: 100 }, (_, i) =>
    post(i % 4 === 3 ? '/api/complete' : '/api/mesh?resolution=0.25', body)));
  clearInterval(sampler);
  peak = Math.max(peak, rssMiB(server.child.pid));
  const count = (s) => replies.filter((r) => r.status === s).length;
  t.diagnostic(`100 clients in ${Date.now() - started} ms: ${count(200)} answered 200, ${count(503)} 503; RSS ${before.toFixed(0)} -> peak ${peak.toFixed(0)} MiB`);
  for (const r of replies) {
    assert.ok(r.status === 200 || r.status === 503, `status ${r.status}`);
    if (r.status === 503) {
      assert.equal(r.json?.error?.kind, 'busy');
      assert.ok(Number(r.headers['retry-after']) >= 1, 'a 503 without Retry-After');
    } else {
      assert.ok(r.json?.mesh || r.json?.overlay, 'a 200 without a mesh or a completion');
    }
  }
  assert.ok(count(200) >= MAX_CONCURRENT, `only ${count(200)} of 100 were served`);
  assert.ok(peak < RSS_BOUND_MIB, `the server grew to ${peak.toFixed(0)} MiB`);
  const again = await post('/api/complete', example('circle'));
  assert.equal(again.status, 200, `after the burst: ${again.status}`);
});

// Completed drawings edited at random (hidden arcs bent, points jittered, visibility and cusps
// moved, stretches collapsed, curves scaled): each is meshed or refused, never a 5xx.
test('randomly edited completed drawings are meshed or refused with a reason, never a 5xx', async (t) => {
  const names = ['bean', 'circle', 'torus_front', 'torus_oblique', 'leg_front', 'two_blobs', 'torus_sphere'];
  const base = names.map((n) => JSON.parse(readFileSync(join(repo, 'tests', 'data', 'completed', `${n}.json`), 'utf8')));
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const edits = [
    (c) => { // bend the hidden points around one place
      const amp = (rnd() - 0.5) * 1.5, at = Math.floor(rnd() * c.points.length), w = 5 + rnd() * 40;
      c.points = c.points.map(([x, y], i) => (c.visible[i] ? [x, y] : [x + amp * Math.exp(-(((i - at) / w) ** 2)), y + 0.7 * amp * Math.exp(-(((i - at) / w) ** 2))]));
    },
    (c) => { const a = rnd() * 0.05; c.points = c.points.map(([x, y]) => [x + a * (rnd() - 0.5), y + a * (rnd() - 0.5)]); },
    (c) => { for (let k = 0; k < 3; k++) { const i = Math.floor(rnd() * c.visible.length); c.visible[i] = !c.visible[i]; } },
    (c) => { const n = c.points.length; c.cusps = c.cusps.map((i) => (i + Math.floor(rnd() * 20) - 10 + n) % n); },
    (c) => { const a = Math.floor(rnd() * c.points.length); for (let k = a; k < Math.min(c.points.length, a + 5); k++) c.points[k] = c.points[a]; },
    (c) => { const s = rnd() * 2; c.points = c.points.map(([x, y]) => [x * s, y * s]); },
  ];
  const counts = { 200: 0, 400: 0, 422: 0 };
  for (let it = 0; it < 120; it++) {
    const d = structuredClone(base[Math.floor(rnd() * base.length)]);
    const edit = edits[Math.floor(rnd() * edits.length)];
    for (const c of d.curves) edit(c);
    const r = await post('/api/mesh?resolution=0.25&fit=none&mesh=base64', JSON.stringify(d));
    assert.ok(r.status < 500, `edit ${edits.indexOf(edit)}: ${r.status} ${r.buf.toString().slice(0, 200)}`);
    if (r.status === 200) assert.equal(r.json.report.closed, true, 'an accepted edit gave an open mesh');
    else assertJsonError(r, [400, 422]);
    counts[r.status] = (counts[r.status] || 0) + 1;
  }
  t.diagnostic(`120 random edits: ${JSON.stringify(counts)}`);
  assert.ok(counts[200] > 10 && counts[422] > 10, `edits meshed and refused: ${JSON.stringify(counts)}`);
});

// Malformed completed drawings are bad input (400) naming the curve and the place, as bad
// strokes are; only hidden contours that cannot be labeled are 422.
test('a completed drawing with a zero-length segment is invalid input naming the curve and the place', async () => {
  const d = JSON.parse(readFileSync(join(repo, 'tests', 'data', 'completed', 'bean.json'), 'utf8'));
  d.curves[0].points[185] = d.curves[0].points[184]; // a hidden point dragged onto its neighbour
  const e = assertJsonError(await post('/api/mesh?fit=none', JSON.stringify(d)), [400], 'invalid_input');
  assert.match(e.message, /curve 0 has a zero-length segment: points 184 and 185 are both at \(-?[\d.]+, -?[\d.]+\)/);
  assert.equal(e.point, 184);
  const few = structuredClone(d);
  few.curves[0] = { points: few.curves[0].points.slice(0, 2), visible: [false, false], label: [1, 1] };
  assert.match(assertJsonError(await post('/api/mesh?fit=none', JSON.stringify(few)), [400], 'invalid_input').message, /curve 0 has fewer than 3 points/);
});

// A completed drawing that is not generic (a cusp put on a crossing) is refused naming the curve,
// the point and the place in the drawing's coordinates (y down), with the generic-ness hint.
test('a non-generic completed drawing is refused naming the curve, the point and the place', async () => {
  const d = JSON.parse(readFileSync(join(repo, 'tests', 'data', 'completed', 'bean.json'), 'utf8'));
  d.curves[0].cusps.push(0); // point 0, at (0, 1) y up, is where the outline crosses the hidden run
  const e = assertJsonError(await post('/api/mesh?fit=none', JSON.stringify(d)), [422], 'not_completable');
  assert.match(e.message, /curve 0 cannot be labeled: a cusp lies on a crossing at \(0, -1\)/);
  assert.equal(e.point, 0);
  assert.match(e.hint, /contours must be generic/);
});

test('a newer request from the same page cancels the older one (409 superseded)', async () => {
  const body = example('torus_front');
  const first = post('/api/mesh?session=apitest&seq=1', body);
  await new Promise((r) => setTimeout(r, 300));
  const second = await post('/api/mesh?session=apitest&seq=2&resolution=0.25', body);
  const older = await first;
  assert.equal(second.status, 200, JSON.stringify(second.json?.error));
  if (older.status === 200) {
    // Only acceptable when the first run was already done before the second arrived.
    assert.ok(older.json.report.total_ms < 300, `the older run was not cancelled (${older.json.report.total_ms} ms)`);
  } else {
    assertJsonError(older, [409], 'superseded');
  }
  // Another session is not affected.
  const other = await post('/api/complete?session=other&seq=1', example('circle'));
  assert.equal(other.status, 200);
});

test('static files: the page, the bundle without brotli, examples, no external scripts', async () => {
  const page = await fetch(server.url + '/', { headers: { 'Accept-Encoding': 'br, gzip' } });
  assert.equal(page.status, 200);
  const html = await page.text();
  assert.match(html, /<canvas id="sketch"/);
  assert.doesNotMatch(html, /src="https?:/, 'the page loads a script from elsewhere');
  assert.match(page.headers.get('content-security-policy'), /default-src 'self'/);
  const js = await new Promise((resolve, reject) => {
    request(server.url + '/app.js', { headers: { 'Accept-Encoding': 'br' } }, (res) => {
      let n = 0;
      res.on('data', (c) => { n += c.length; });
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, length: n }));
    }).on('error', reject).end();
  });
  assert.equal(js.status, 200);
  assert.match(js.headers['content-type'], /^application\/javascript/);
  assert.equal(js.headers['content-encoding'], undefined, 'app.js was compressed per request');
  assert.ok(js.length > 100000, 'the bundle does not contain three.js');
  const list = await (await fetch(server.url + '/examples/index.json')).json();
  assert.ok(list.some((e) => e.name === 'bean') && list.some((e) => e.name === 'circle'));
  const missing = await fetch(server.url + '/no-such-file.js');
  assert.equal(missing.status, 404);
});

test('a second server on a busy port, or a missing --web-root, fails with a message', async () => {
  const { spawnSync } = await import('node:child_process');
  const { cli } = await import('./harness.mjs');
  const port = new URL(server.url).port;
  const busy = spawnSync(cli, ['serve', '--port', port], { encoding: 'utf8', timeout: 10000 });
  assert.equal(busy.status, 6, `busy port: status ${busy.status}, stderr ${busy.stderr}`);
  assert.match(busy.stderr, /cannot listen on 127\.0\.0\.1:\d+/);
  const root = spawnSync(cli, ['serve', '--port', '0', '--web-root', join(repo, 'no-such-dir')], { encoding: 'utf8', timeout: 10000 });
  assert.equal(root.status, 6);
  assert.match(root.stderr, /no index\.html/);
});

test('a sketch sent form-encoded (curl -d) is read like any body, whatever its size', async () => {
  const body = example('snake'); // over httplib's own 8 KiB cap for form bodies
  assert.ok(body.length > 8192);
  const form = await post('/api/complete', body, { 'Content-Type': 'application/x-www-form-urlencoded' });
  assert.equal(form.status, 200, JSON.stringify(form.json?.error));
  // Its key=value pairs are not taken for query parameters.
  const e = assertJsonError(await post('/api/mesh', 'format=dwg&resolution=abc', { 'Content-Type': 'application/x-www-form-urlencoded' }), [400], 'invalid_input');
  assert.doesNotMatch(e.message, /parameter/);
  const multi = '--b\r\nContent-Disposition: form-data; name="f"\r\n\r\n' + example('circle') + '\r\n--b--\r\n';
  const m = assertJsonError(await post('/api/mesh', multi, { 'Content-Type': 'multipart/form-data; boundary=b' }), [415], 'unsupported_media_type');
  assert.match(m.hint, /application\/json/);
});

test('random bytes, under any content type, get a 4xx JSON error, never a 5xx', async () => {
  let seed = 12345;
  const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  const bytes = (n) => Buffer.from(Array.from({ length: n }, () => Math.floor(rand() * 256)));
  const types = ['application/json', 'image/svg+xml', 'text/plain', 'application/x-www-form-urlencoded', 'application/octet-stream', ''];
  for (let k = 0; k < 24; k++) {
    const size = [1000, 10000, 100000, 330000][k % 4];
    const type = types[k % types.length];
    const path = ['/api/mesh', '/api/complete', '/api/sketch'][k % 3];
    const headers = type ? { 'Content-Type': type } : { 'Content-Type': '' };
    const r = await post(path, bytes(size), headers);
    assert.ok(r.status >= 400 && r.status < 500, `${path} ${size} bytes as '${type}': ${r.status} ${r.buf.toString('utf8', 0, 200)}`);
    assert.ok(r.json?.error, `${path}: not a JSON error`);
  }
});
