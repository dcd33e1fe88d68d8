// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the web tests: where things are, and a `smoothsketch serve` child on a free
// loopback port (--port 0; the server prints the port it bound).
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const cli = process.env.SMOOTHSKETCH_CLI || join(repo, 'build', 'apps', 'smoothsketch');
export const webRoot = process.env.SMOOTHSKETCH_WEB_ROOT || join(repo, 'build', 'apps', 'smoothsketch-web');
export const outDir = process.env.SMOOTHSKETCH_E2E_OUT || join(repo, 'build', 'e2e');
// playwright-core is a devDependency of the web app (apps/web/node_modules).
export const requireWeb = createRequire(join(repo, 'apps', 'web', 'package.json'));

export async function startServer(args = []) {
  const child = spawn(cli, ['serve', '--host', '127.0.0.1', '--port', '0', '--web-root', webRoot, ...args],
    { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  const url = await new Promise((resolveUrl, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`server did not start in 10 s: ${stderr}`)), 10000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/serving (http:\/\/127\.0\.0\.1:\d+)\//);
      if (m) { clearTimeout(timer); resolveUrl(m[1]); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`server exited (${code}): ${stderr}`)); });
  });
  const exited = new Promise((r) => child.on('exit', (code, signal) => r({ code, signal })));
  return {
    url,
    child,
    get stderr() { return stderr; },
    async stop() {
      if (child.exitCode !== null) return exited;
      child.kill('SIGTERM'); // this child only, by its pid
      const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
      const r = await exited;
      clearTimeout(timer);
      return r;
    },
  };
}

// GLB container checks (glTF 2.0 binary): header, JSON chunk, BIN chunk, accessor counts.
export function parseGlb(buf) {
  const dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
  const fail = (m) => { throw new Error(`invalid GLB: ${m}`); };
  if (buf.byteLength < 20) fail('shorter than a header');
  if (dv.getUint32(0, true) !== 0x46546c67) fail('magic is not "glTF"');
  const version = dv.getUint32(4, true);
  if (version !== 2) fail(`version ${version}, expected 2`);
  if (dv.getUint32(8, true) !== buf.byteLength) fail(`length field ${dv.getUint32(8, true)} != file size ${buf.byteLength}`);
  const jsonLength = dv.getUint32(12, true);
  if (dv.getUint32(16, true) !== 0x4e4f534a) fail('first chunk is not JSON');
  if (jsonLength % 4 !== 0) fail('JSON chunk not 4-byte aligned');
  const json = JSON.parse(new TextDecoder().decode(buf.subarray(20, 20 + jsonLength)));
  let bin = null;
  const binStart = 20 + jsonLength;
  if (binStart < buf.byteLength) {
    const binLength = dv.getUint32(binStart, true);
    if (dv.getUint32(binStart + 4, true) !== 0x004e4942) fail('second chunk is not BIN');
    if (binStart + 8 + binLength > buf.byteLength) fail('BIN chunk overruns the file');
    bin = buf.subarray(binStart + 8, binStart + 8 + binLength);
  }
  const prim = json.meshes?.[0]?.primitives?.[0];
  if (!prim) fail('no mesh primitive');
  const position = json.accessors[prim.attributes.POSITION];
  const indices = json.accessors[prim.indices];
  for (const a of [position, indices]) {
    const view = json.bufferViews[a.bufferView];
    if (!bin || (view.byteOffset || 0) + view.byteLength > bin.byteLength) fail('accessor outside the BIN chunk');
  }
  return { version, json, bin, vertexCount: position.count, indexCount: indices.count, min: position.min, max: position.max };
}
