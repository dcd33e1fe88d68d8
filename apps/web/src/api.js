// SPDX-License-Identifier: GPL-3.0-or-later
// Talks to the server. Each new drawing supersedes the previous requests (aborted), and a
// 503 "busy" (the server bounds concurrent work) is retried with backoff while still current.

export class ApiError extends Error {
  constructor(info, status) {
    super(info.message || `HTTP ${status}`);
    this.info = info;
    this.status = status;
  }
}

function sleep(ms, signal) {
  return new Promise((resolve, reject) => {
    const t = setTimeout(resolve, ms);
    signal?.addEventListener('abort', () => { clearTimeout(t); reject(new DOMException('aborted', 'AbortError')); }, { once: true });
  });
}

async function post(path, body, params, signal, responseType = 'json') {
  const query = new URLSearchParams(params).toString();
  for (let attempt = 0; ; attempt++) {
    const res = await fetch(`${path}${query ? '?' + query : ''}`, {
      method: 'POST', body, signal, headers: { 'Content-Type': 'application/json' },
    });
    if (res.status === 503 && attempt < 30) {
      await sleep(Math.min(1500, 150 * (attempt + 1)), signal);
      continue;
    }
    if (!res.ok) {
      let info;
      try { info = (await res.json()).error || {}; } catch { info = { message: `HTTP ${res.status}` }; }
      throw new ApiError(info, res.status);
    }
    if (responseType === 'blob') return { blob: await res.blob(), report: JSON.parse(res.headers.get('X-Smoothsketch-Report') || 'null') };
    return res.json();
  }
}

export class Requester {
  constructor() { this.controller = null; }

  // Aborts whatever is in flight and returns a signal for the new round.
  supersede() {
    this.controller?.abort();
    this.controller = new AbortController();
    return this.controller.signal;
  }

  complete(sketchJson, params, signal) { return post('/api/complete', sketchJson, params, signal); }
  mesh(sketchJson, params, signal) { return post('/api/mesh', sketchJson, { ...params, format: 'json' }, signal); }
  exportMesh(sketchJson, params, format) { return post('/api/mesh', sketchJson, { ...params, format }, undefined, 'blob'); }
  convert(text, contentType) {
    return fetch('/api/sketch', { method: 'POST', body: text, headers: { 'Content-Type': contentType } })
      .then(async (res) => {
        const j = await res.json();
        if (!res.ok) throw new ApiError(j.error || {}, res.status);
        return j;
      });
  }
}

export function isAbort(e) { return e?.name === 'AbortError'; }
