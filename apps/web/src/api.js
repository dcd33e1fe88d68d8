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

async function post(path, body, params, signal, responseType = 'json', retries = 30) {
  const query = new URLSearchParams(params).toString();
  for (let attempt = 0; ; attempt++) {
    const res = await fetch(`${path}${query ? '?' + query : ''}`, {
      method: 'POST', body, signal, headers: { 'Content-Type': 'application/json' },
    });
    if (res.status === 503 && attempt < retries) {
      await sleep(Math.min(1500, 150 * (attempt + 1)), signal);
      continue;
    }
    if (!res.ok) {
      let info;
      try { info = (await res.json()).error || {}; } catch { info = { message: `HTTP ${res.status}` }; }
      throw new ApiError(info, res.status);
    }
    if (responseType === 'lines') { performance.mark('mesh:headers'); return readLines(res); }
    if (responseType === 'blob') return { blob: await res.blob(), report: JSON.parse(res.headers.get('X-Smoothsketch-Report') || 'null') };
    return res.json();
  }
}

// An NDJSON reply: resolves with the first line's value as soon as it is in, and
// `rest`, a promise of the second line's.
async function readLines(res) {
  const reader = res.body.getReader();
  const decoder = new TextDecoder();
  // Chunks are kept until a line is complete and searched only where new (a 1 MB line comes in
  // dozens of chunks).
  let chunks = [];
  let rest = '';
  const nextLine = async () => {
    for (let text = rest; ;) {
      const nl = text.indexOf('\n');
      if (nl >= 0) {
        const line = chunks.join('') + text.slice(0, nl);
        chunks = [];
        rest = text.slice(nl + 1);
        return JSON.parse(line);
      }
      chunks.push(text);
      const { value, done } = await reader.read();
      if (done) throw new Error('the reply ended early');
      text = decoder.decode(value, { stream: true });
    }
  };
  const first = await nextLine();
  const second = nextLine();
  second.catch(() => {}); // a superseded round never reads it
  return { ...first, rest: second };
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
  // Outside the rounds (not superseding them, not retried when busy): the live completion.
  completeOnce(sketchJson, params, signal) { return post('/api/complete', sketchJson, params, signal, 'json', 0); }
  // The mesh first; `rest` then brings {fit} (the server computes it after sending the mesh).
  // The mesh arrives as base64 float32 / uint32 arrays (a third of the bytes, no number parsing).
  async mesh(sketchJson, params, signal) {
    performance.mark('mesh:request');
    const reply = await post('/api/mesh', sketchJson, { ...params, format: 'json', fit: 'after', mesh: 'base64' }, signal, 'lines');
    performance.mark('mesh:parsed');
    return { ...reply, mesh: decodeMesh(reply.mesh) };
  }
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

// {vertices, faces} as typed arrays, from either encoding of the reply.
export function decodeMesh(mesh) {
  if (mesh.encoding !== 'base64-le') return { vertices: Float32Array.from(mesh.vertices), faces: Uint32Array.from(mesh.faces) };
  const bytes = (b64) => {
    const text = atob(b64);
    const out = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) out[i] = text.charCodeAt(i);
    return out.buffer;
  };
  return { vertices: new Float32Array(bytes(mesh.vertices)), faces: new Uint32Array(bytes(mesh.faces)) };
}

export function isAbort(e) { return e?.name === 'AbortError'; }
