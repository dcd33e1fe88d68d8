// SPDX-License-Identifier: GPL-3.0-or-later
// The 2D drawing canvas: pointer input (mouse, pen, touch), strokes with direction arrows,
// T-junction snapping feedback, selection, and the server's completion overlay.
import { attachNavigation } from './canvas-navigation.js';
import { bend, hiddenCuspPoints, hiddenHandles } from './hidden-edit.js';
import { bounds, endpointKinds, finishStroke, nearestOnStrokes, screenArea } from './sketch-model.js';

const COLORS = {
  stroke: '#1d2330', selected: '#1f6feb', error: '#d1242f', hidden: '#8250df', cusp: '#d4700c',
  t: '#1a7f37', label: '#57606a', live: '#1f6feb', grid: '#eef1f5', flipped: '#0a7d8c',
};

export class CanvasView {
  constructor(canvas, model) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.model = model;
    this.tool = 'draw';
    this.selected = -1;
    this.errorStroke = -1;
    this.reversed = new Set(); // input strokes the server runs the other way (arrows follow it)
    this.errorPoint = null;   // [x, y] in drawing units: ringed on top of everything
    this.overlay = null;      // from /api/complete or /api/mesh (drawing frame)
    this.showLabels = true;
    this.live = null;         // points of the stroke being drawn
    this.pointerId = null;
    this.view = { s: 1, ox: 0, oy: 0 };
    this.overlayStats = { hiddenSegments: 0, hiddenCusps: 0, labels: 0, curves: 0 };
    this.onSelect = () => {};
    this.handles = [];        // hidden cusps and hidden-arc middles the pointer can drag
    this.dragging = null;     // {handle, original curves, start point} while one is dragged
    this.onHiddenEdit = () => {}; // (curves) when a drag ends: the edited completed drawing
    this.onLiveStroke = () => {}; // (stroke or null) while the pen moves
    this.liveOverlay = null;  // the completion of the drawing with the stroke being drawn
    this.attach();
    attachNavigation(this);
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  // Drawing units <-> canvas CSS pixels.
  toScreen([x, y]) { return [x * this.view.s + this.view.ox, y * this.view.s + this.view.oy]; }
  toDrawing(cx, cy) { return [(cx - this.view.ox) / this.view.s, (cy - this.view.oy) / this.view.s]; }

  resize() {
    const r = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.round(r.width * dpr));
    this.canvas.height = Math.max(1, Math.round(r.height * dpr));
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    // A fitted drawing stays fitted as the canvas changes width (a phone turned, panes stacked);
    // its height follows the footer's messages and pictures, which must not move the drawing
    // under the pen (a hidden cusp being dragged when an error appears).
    const widthChanged = r.width !== this.fittedWidth;
    if (this.fitted && widthChanged) this.fit(); else this.render();
  }

  // Fit the current strokes into the canvas (after loading a file or an example).
  fit() {
    const b = bounds(this.model.strokes);
    const r = this.canvas.getBoundingClientRect();
    this.fitted = Number.isFinite(b.x0);
    this.fittedWidth = r.width;
    if (!Number.isFinite(b.x0) || r.width === 0) { this.view = { s: 1, ox: 0, oy: 0 }; return this.render(); }
    const w = Math.max(b.x1 - b.x0, 1), h = Math.max(b.y1 - b.y0, 1);
    const s = 0.8 * Math.min(r.width / w, r.height / h);
    this.view = { s, ox: r.width / 2 - s * (b.x0 + b.x1) / 2, oy: r.height / 2 - s * (b.y0 + b.y1) / 2 };
    this.render();
  }

  attach() {
    const c = this.canvas;
    c.style.touchAction = 'none'; // pen and touch draw instead of scrolling
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 || this.pointerId !== null) return;
      const p = this.eventPoint(e);
      const handle = this.handleAt(p);
      if (handle) {
        this.pointerId = e.pointerId;
        c.setPointerCapture(e.pointerId);
        this.dragging = { handle, original: this.overlay.curves, start: p };
        return;
      }
      if (this.tool === 'select') {
        this.select(this.pick(p));
        return;
      }
      this.pointerId = e.pointerId;
      c.setPointerCapture(e.pointerId);
      this.live = [p];
      this.render();
    });
    c.addEventListener('pointermove', (e) => {
      if (this.pointerId === null) {
        c.style.cursor = this.handleAt(this.eventPoint(e)) ? 'grab' : '';
        return;
      }
      if (e.pointerId === this.pointerId && this.dragging) return this.dragTo(this.eventPoint(e));
      if (e.pointerId !== this.pointerId || !this.live) return;
      const events = e.getCoalescedEvents ? e.getCoalescedEvents() : [e];
      for (const ev of events.length ? events : [e]) this.live.push(this.eventPoint(ev));
      this.render();
      this.onLiveStroke(this.liveStroke());
    });
    const end = (e) => {
      if (e.pointerId !== this.pointerId) return;
      this.pointerId = null;
      if (this.dragging) {
        const moved = this.dragTo(this.eventPoint(e));
        this.dragging = null;
        this.releasedAt = performance.now();
        if (moved) this.onHiddenEdit(this.overlay.curves);
        return;
      }
      const raw = this.live;
      this.live = null;
      const stroke = raw && this.liveStroke(raw);
      this.releasedAt = performance.now(); // the page's release -> mesh measurement starts here
      if (stroke) this.model.add(stroke); else this.render();
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
  }

  // The stroke being drawn as it would be stored if the pen were lifted now (or null).
  liveStroke(raw = this.live) {
    return raw && finishStroke(raw, bounds(this.model.strokes, raw).diagonal, 12 / this.view.s);
  }

  // Drops the stroke being drawn (a second finger turned it into a pinch).
  cancelStroke() {
    if (this.pointerId !== null && this.canvas.hasPointerCapture(this.pointerId)) this.canvas.releasePointerCapture(this.pointerId);
    this.pointerId = null;
    this.live = null;
    if (this.dragging) this.overlay = { ...this.overlay, curves: this.dragging.original, hidden_cusps: hiddenCuspPoints(this.dragging.original) };
    this.dragging = null;
    this.render();
  }

  // The handle within reach of p (hidden cusps first), or null.
  handleAt(p) {
    let best = null, bestD = 10 / this.view.s;
    for (const h of this.handles) {
      const [x, y] = this.overlay.curves[h.curve].points[h.point];
      const d = Math.hypot(x - p[0], y - p[1]) - (h.kind === 'cusp' ? 2 / this.view.s : 0);
      if (d < bestD) { bestD = d; best = h; }
    }
    return best;
  }

  // Moves the dragged handle to p; true once the hidden contour has moved.
  dragTo(p) {
    const { handle, original, start } = this.dragging;
    const dx = p[0] - start[0], dy = p[1] - start[1];
    if (Math.hypot(dx, dy) * this.view.s < 1) return false;
    const curves = bend(original, handle, dx, dy);
    this.overlay = { ...this.overlay, curves, hidden_cusps: hiddenCuspPoints(curves) };
    this.render();
    return true;
  }

  eventPoint(e) {
    const r = this.canvas.getBoundingClientRect();
    return this.toDrawing(e.clientX - r.left, e.clientY - r.top);
  }

  pick(p) {
    const near = nearestOnStrokes(p, this.model.strokes);
    return near.distance * this.view.s < 12 ? near.stroke : -1;
  }

  select(i) {
    this.selected = i;
    this.onSelect(i);
    this.render();
  }

  render() {
    const ctx = this.ctx;
    const r = this.canvas.getBoundingClientRect();
    ctx.clearRect(0, 0, r.width, r.height);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, r.width, r.height);
    this.drawGrid(r);
    this.drawOverlay();
    const strokes = this.model.strokes;
    this.flippedStrokes = [];
    strokes.forEach((s, i) => {
      const color = i === this.errorStroke ? COLORS.error : i === this.selected ? COLORS.selected : COLORS.stroke;
      const flipped = this.reversed.has(i) || this.usedReversed(i);
      if (flipped) this.flippedStrokes.push(i);
      // Arrows show the direction the pipeline used; a re-oriented stroke's arrows are teal.
      this.drawStroke(flipped ? [...s.points].reverse() : s.points, s.closed, color,
        i === this.selected || i === this.errorStroke ? 3 : 2, flipped ? COLORS.flipped : color);
    });
    if (this.live && this.live.length > 1) this.drawStroke(this.live, false, COLORS.live, 2);
    // Labels, then the markers, last so that neither strokes nor arrowheads hide them.
    if (this.overlay && this.showLabels)
      for (const c of this.overlay.curves || []) this.overlayStats.labels += this.drawLabels(c, c.points.map((p) => this.toScreen(p)));
    this.drawEndpoints();
    this.drawHandles();
    this.drawErrorPoint();
  }

  // Hidden cusps get a ring and hidden arcs a dot at their middle: both can be dragged.
  drawHandles() {
    // Not on a stand-in overlay (the live completion of a drawing just changed).
    this.handles = this.overlay && !this.overlay.provisional && !this.live ? hiddenHandles(this.overlay.curves || []) : [];
    const ctx = this.ctx;
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = COLORS.hidden;
    ctx.fillStyle = '#fff';
    for (const h of this.handles) {
      const [x, y] = this.toScreen(this.overlay.curves[h.curve].points[h.point]);
      const active = this.dragging?.handle.curve === h.curve && this.dragging?.handle.point === h.point;
      ctx.beginPath();
      ctx.arc(x, y, h.kind === 'cusp' ? 9 : 5, 0, 2 * Math.PI);
      if (h.kind === 'arc') ctx.fill();
      ctx.lineWidth = active ? 3 : 1.5;
      ctx.stroke();
    }
  }

  // Whether the server used closed stroke i the other way round (re-oriented).
  usedReversed(i) {
    const s = this.model.strokes[i];
    if (!s?.closed || !this.overlay?.strokes) return false;
    const used = this.overlay.strokes.filter((u) => u.source === i && u.closed);
    if (used.length !== 1) return false;
    return Math.sign(screenArea(used[0].points)) !== Math.sign(screenArea(s.points));
  }

  drawErrorPoint() {
    if (!this.errorPoint) return;
    const [x, y] = this.toScreen(this.errorPoint);
    const ctx = this.ctx;
    ctx.strokeStyle = COLORS.error;
    ctx.lineWidth = 3;
    for (const radius of [10, 16]) {
      ctx.beginPath();
      ctx.arc(x, y, radius, 0, 2 * Math.PI);
      ctx.stroke();
    }
  }

  drawGrid(r) {
    const ctx = this.ctx;
    ctx.strokeStyle = COLORS.grid;
    ctx.lineWidth = 1;
    // Every 40 drawing units (x5 while that is under 12 px): the grid zooms and pans too.
    let step = 40 * this.view.s;
    while (step < 12) step *= 5;
    const x0 = ((this.view.ox % step) + step) % step, y0 = ((this.view.oy % step) + step) % step;
    ctx.beginPath();
    for (let x = x0; x < r.width; x += step) { ctx.moveTo(Math.round(x) + 0.5, 0); ctx.lineTo(Math.round(x) + 0.5, r.height); }
    for (let y = y0; y < r.height; y += step) { ctx.moveTo(0, Math.round(y) + 0.5); ctx.lineTo(r.width, Math.round(y) + 0.5); }
    ctx.stroke();
  }

  drawStroke(points, closed, color, width, arrowColor = color) {
    const ctx = this.ctx;
    const pts = points.map((p) => this.toScreen(p));
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = width;
    ctx.lineJoin = ctx.lineCap = 'round';
    ctx.beginPath();
    pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    if (closed) ctx.closePath();
    ctx.stroke();
    // Direction arrows every ~70 px of arc, and one at the end: the surface is on the left.
    const seq = closed ? [...pts, pts[0]] : pts;
    let acc = 35;
    for (let i = 1; i < seq.length; i++) {
      const [ax, ay] = seq[i - 1], [bx, by] = seq[i];
      const len = Math.hypot(bx - ax, by - ay);
      acc += len;
      const last = !closed && i === seq.length - 1;
      if ((acc >= 70 || last) && len > 0) {
        acc = 0;
        this.arrow(bx, by, (bx - ax) / len, (by - ay) / len, arrowColor);
      }
    }
  }

  arrow(x, y, dx, dy, color) {
    const ctx = this.ctx;
    const s = 7;
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.moveTo(x + dx * s, y + dy * s);
    ctx.lineTo(x - dx * s - dy * s * 0.6, y - dy * s + dx * s * 0.6);
    ctx.lineTo(x - dx * s + dy * s * 0.6, y - dy * s - dx * s * 0.6);
    ctx.closePath();
    ctx.fill();
  }

  // Live snapping feedback: a T-junction end gets a green bar on its occluder, a free end
  // (a cusp) an orange ring. Includes the stroke being drawn.
  drawEndpoints() {
    const strokes = [...this.model.strokes];
    if (this.live && this.live.length > 1) strokes.push({ points: this.live, closed: false });
    const { endpoints } = endpointKinds(strokes);
    const ctx = this.ctx;
    for (const e of endpoints) {
      const [x, y] = this.toScreen(e.kind === 'T' ? e.snap : e.position);
      ctx.lineWidth = 2;
      if (e.kind === 'T') {
        ctx.strokeStyle = COLORS.t;
        ctx.beginPath();
        ctx.arc(x, y, 6, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.fillStyle = COLORS.t;
        ctx.font = 'bold 11px sans-serif';
        ctx.fillText('T', x + 7, y - 7);
      } else {
        ctx.strokeStyle = COLORS.cusp;
        ctx.beginPath();
        ctx.arc(x, y, 4, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
    this.endpointStats = { t: endpoints.filter((e) => e.kind === 'T').length, cusp: endpoints.filter((e) => e.kind !== 'T').length };
  }

  // Completed drawing: hidden contours dashed, Huffman labels, hidden cusps.
  drawOverlay() {
    const stats = { hiddenSegments: 0, hiddenCusps: 0, labels: 0, curves: 0 };
    this.overlayStats = stats;
    const o = this.live && this.liveOverlay ? this.liveOverlay : this.overlay;
    if (!o) return;
    const ctx = this.ctx;
    for (const c of o.curves || []) {
      stats.curves++;
      const n = c.points.length;
      const pts = c.points.map((p) => this.toScreen(p));
      ctx.setLineDash([7, 5]);
      ctx.strokeStyle = COLORS.hidden;
      ctx.lineWidth = 2;
      ctx.beginPath();
      // One subpath per run of hidden segments, so the dash pattern flows along the curve.
      let open = false;
      for (let i = 0; i < n; i++) {
        if (c.visible[i]) { open = false; continue; }
        const a = pts[i], b = pts[(i + 1) % n];
        if (!open) ctx.moveTo(a[0], a[1]);
        ctx.lineTo(b[0], b[1]);
        open = true;
        stats.hiddenSegments++;
      }
      ctx.stroke();
      ctx.setLineDash([]);
    }
    for (const p of o.hidden_cusps || []) {
      const [x, y] = this.toScreen(p);
      ctx.fillStyle = COLORS.hidden;
      ctx.beginPath();
      ctx.moveTo(x, y - 6); ctx.lineTo(x + 6, y); ctx.lineTo(x, y + 6); ctx.lineTo(x - 6, y);
      ctx.closePath();
      ctx.fill();
      stats.hiddenCusps++;
    }
  }

  // One label per run of segments with the same label and visibility, beside its middle.
  drawLabels(c, pts) {
    const n = pts.length;
    if (!n) return 0;
    const key = (i) => `${c.visible[i]}:${c.label[i]}`;
    let start = 0;
    while (start < n && key(start) === key((start + n - 1) % n)) start++;
    if (start === n) start = 0; // one run around the whole curve
    let count = 0;
    const ctx = this.ctx;
    ctx.font = '12px sans-serif';
    for (let i = 0; i < n;) {
      const a = (start + i) % n;
      let len = 1;
      while (len < n && key((a + len) % n) === key(a)) len++;
      const mid = (a + Math.floor(len / 2)) % n;
      const p = pts[mid], q = pts[(mid + 1) % n];
      const dx = q[0] - p[0], dy = q[1] - p[1], l = Math.hypot(dx, dy) || 1;
      // Left of the direction as seen (y down): (dy, -dx).
      const x = p[0] + 12 * dy / l - 4, y = p[1] - 12 * dx / l + 4;
      ctx.lineWidth = 3;
      ctx.strokeStyle = '#fff';
      ctx.strokeText(String(c.label[a]), x, y);
      ctx.fillStyle = c.visible[a] ? COLORS.label : COLORS.hidden;
      ctx.fillText(String(c.label[a]), x, y);
      count++;
      i += len;
    }
    return count;
  }
}
