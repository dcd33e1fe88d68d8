// SPDX-License-Identifier: GPL-3.0-or-later
// Bundles the page (three.js included, no CDN) into --outdir, with the repository's examples.
// Usage: node build.mjs --outdir DIR
import { build } from 'esbuild';
import { cpSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const outdir = resolve(arg('--outdir', join(here, 'dist')));
const examplesDir = resolve(arg('--examples', join(here, '..', '..', 'examples')));

mkdirSync(join(outdir, 'examples'), { recursive: true });
await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'esm',
  minify: true,
  sourcemap: true,
  target: ['es2020'],
  outfile: join(outdir, 'app.js'),
  logLevel: 'warning',
});
await build({
  entryPoints: [join(here, 'src', 'open-worker.js')],
  bundle: true,
  format: 'esm',
  minify: true,
  target: ['es2020'],
  outfile: join(outdir, 'open-worker.js'),
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) cpSync(join(here, 'src', f), join(outdir, f));

// The gallery: every examples/*.json, listed in examples/index.json with its stroke count.
const gallery = [];
for (const name of readdirSync(examplesDir).filter((n) => n.endsWith('.json')).sort()) {
  const text = readFileSync(join(examplesDir, name), 'utf8');
  const sketch = JSON.parse(text);
  if (sketch.format !== 'smoothsketch-strokes') continue;
  writeFileSync(join(outdir, 'examples', name), text);
  gallery.push({ name: name.replace(/\.json$/, ''), file: `examples/${name}`, strokes: sketch.strokes.length });
}
writeFileSync(join(outdir, 'examples', 'index.json'), JSON.stringify(gallery, null, 1));
console.log(`web app built into ${outdir} (${gallery.length} examples)`);
