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
    if (responseType === 'lines') return readLines(res);
    if (responseType === 'blob') return { blob: await res.blob(), report: JSON.parse(res.headers.get('X-Smoothsketch-Report') || 'null') };
    return res.json();
  }
}

// An NDJSON reply: resolves with the first line's value as soon as it is in, and
// `rest`, a promise of the second line's.
async function readLines(res) {
  const reader = res.body.getReader();
  const decoder = new TextDecoder();
  let text = '';
  const nextLine = async () => {
    for (;;) {
      const nl = text.indexOf('\n');
      if (nl >= 0) {
        const line = text.slice(0, nl);
        text = text.slice(nl + 1);
        return JSON.parse(line);
      }
      const { value, done } = await reader.read();
      if (done) throw new Error('the reply ended early');
      text += decoder.decode(value, { stream: true });
    }
  };
  const first = await nextLine();
  const rest = nextLine();
  rest.catch(() => {}); // a superseded round never reads it
  return { ...first, rest };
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
  // The mesh first; `rest` then brings {fit} (the server computes it after sending the mesh).
  mesh(sketchJson, params, signal) { return post('/api/mesh', sketchJson, { ...params, format: 'json', fit: 'after' }, signal, 'lines'); }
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
