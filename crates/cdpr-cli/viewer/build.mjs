// Builds ../src/view/three.min.js (three.js + OrbitControls + ConvexGeometry as one IIFE
// defining the global THREE) and copies three.js's licence beside it, from the versions
// pinned in package-lock.json (`npm ci` first).
//
//   node build.mjs          write the bundle and the licence
//   node build.mjs --check  exit 1 unless the committed files are what this build makes
import { build } from 'esbuild';
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '..', 'src', 'view');
const version = (name) =>
  JSON.parse(readFileSync(join(here, 'node_modules', name, 'package.json'), 'utf8')).version;

const banner =
  `/*! three@${version('three')} (MIT licence: three-LICENSE) with OrbitControls and ` +
  `ConvexGeometry, bundled by esbuild@${version('esbuild')} from viewer/entry.js; ` +
  'rebuild with `npm ci && npm run build` in crates/cdpr-cli/viewer. */';

const result = await build({
  entryPoints: [join(here, 'entry.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  globalName: 'THREE',
  target: 'es2020',
  legalComments: 'none',
  banner: { js: banner },
  write: false,
  logLevel: 'warning',
});
const files = [
  ['three.min.js', result.outputFiles[0].text],
  ['three-LICENSE', readFileSync(join(here, 'node_modules', 'three', 'LICENSE'), 'utf8')],
];

if (process.argv.includes('--check')) {
  let stale = false;
  for (const [name, text] of files) {
    let committed = '';
    try { committed = readFileSync(join(out, name), 'utf8'); } catch { /* missing */ }
    if (committed !== text) {
      console.error(`src/view/${name} is not what viewer/build.mjs builds from the lock file`);
      stale = true;
    }
  }
  process.exit(stale ? 1 : 0);
}
for (const [name, text] of files) writeFileSync(join(out, name), text);
console.log(`wrote src/view/three.min.js (${files[0][1].length} bytes) and src/view/three-LICENSE`);
