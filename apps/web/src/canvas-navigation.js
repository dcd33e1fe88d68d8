// SPDX-License-Identifier: GPL-3.0-or-later
// Zoom and pan of the drawing canvas: wheel or pinch to zoom about the pointer, drag with the
// middle button or with Space held to pan, 0 to fit the drawing. Only the view changes: strokes
// stay in drawing units.

const MIN_SCALE = 0.05, MAX_SCALE = 40;

export function attachNavigation(view) {
  const c = view.canvas;
  let space = false;
  let pan = null;                  // {id, x, y, ox, oy} while panning
  const touches = new Map();       // touch pointer id -> [x, y] (canvas px)
  let pinch = null;                // {distance, mid, view} while two fingers are down

  const local = (e) => {
    const r = c.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  // Scales the view by f about canvas point [x, y].
  const zoomAbout = ([x, y], f, from = view.view) => {
    const s = Math.min(MAX_SCALE, Math.max(MIN_SCALE, from.s * f));
    const k = s / from.s;
    view.view = { s, ox: x - (x - from.ox) * k, oy: y - (y - from.oy) * k };
    view.fitted = false;
  };
  const stop = (e) => { e.preventDefault(); e.stopImmediatePropagation(); };

  c.addEventListener('wheel', (e) => {
    e.preventDefault();
    zoomAbout(local(e), Math.exp(-e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015)));
    view.render();
  }, { passive: false });

  // Capture phase: these run before the drawing's own handlers and keep them out.
  c.addEventListener('pointerdown', (e) => {
    if (e.pointerType === 'touch') {
      touches.set(e.pointerId, local(e));
      if (touches.size === 2) {
        view.cancelStroke(); // the first finger began a stroke: it was the start of a pinch
        const [a, b] = [...touches.values()];
        pinch = { distance: Math.hypot(a[0] - b[0], a[1] - b[1]) || 1, mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], view: view.view };
        c.setPointerCapture(e.pointerId);
        return stop(e);
      }
    }
    if (e.button === 1 || (e.button === 0 && space)) {
      const [x, y] = local(e);
      pan = { id: e.pointerId, x, y, ox: view.view.ox, oy: view.view.oy };
      c.setPointerCapture(e.pointerId);
      c.style.cursor = 'grabbing';
      stop(e);
    }
  }, { capture: true });

  c.addEventListener('pointermove', (e) => {
    if (pinch && touches.has(e.pointerId)) {
      touches.set(e.pointerId, local(e));
      const [a, b] = [...touches.values()];
      const mid = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      const moved = { ...pinch.view, ox: pinch.view.ox + mid[0] - pinch.mid[0], oy: pinch.view.oy + mid[1] - pinch.mid[1] };
      zoomAbout(mid, Math.hypot(a[0] - b[0], a[1] - b[1]) / pinch.distance, moved);
      view.render();
      return stop(e);
    }
    if (pan && e.pointerId === pan.id) {
      const [x, y] = local(e);
      view.view = { ...view.view, ox: pan.ox + x - pan.x, oy: pan.oy + y - pan.y };
      view.fitted = false;
      view.render();
      stop(e);
    }
  }, { capture: true });

  const end = (e) => {
    if (touches.delete(e.pointerId) && pinch) {
      if (touches.size < 2) pinch = null;
      return stop(e);
    }
    if (pan && e.pointerId === pan.id) {
      pan = null;
      c.style.cursor = space ? 'grab' : '';
      stop(e);
    }
  };
  c.addEventListener('pointerup', end, { capture: true });
  c.addEventListener('pointercancel', end, { capture: true });
  c.addEventListener('auxclick', (e) => e.preventDefault()); // no middle-click paste or scroll

  const typing = (e) => [HTMLInputElement, HTMLSelectElement, HTMLTextAreaElement, HTMLButtonElement].some((t) => e.target instanceof t);
  window.addEventListener('keydown', (e) => {
    if (typing(e)) return;
    if (e.code === 'Space' && !e.repeat) { space = true; c.style.cursor = 'grab'; e.preventDefault(); }
    else if (e.key === '0' && !e.ctrlKey && !e.metaKey) view.fit();
  });
  window.addEventListener('keyup', (e) => {
    if (e.code === 'Space') { space = false; if (!pan) c.style.cursor = ''; }
  });
}
