#!/usr/bin/env node
// The package as a user gets it: `npm pack`, install the tarball into an empty project, run the
// README's library examples there (the code blocks marked `<!-- smoke-package: ... -->`, so README
// and test cannot drift apart) and `npx ffd`. Needs dist/ built (npm ci / npm run build:lib does).
// Prints one line per check; exits 1 on the first failure.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';

const root = fileURLToPath(new URL('..', import.meta.url));
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const npx = process.platform === 'win32' ? 'npx.cmd' : 'npx';
const run = (command, args, cwd) => execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const ok = (what) => console.log(`smoke-package: ok: ${what}`);

/** The README's code block after `<!-- smoke-package: NAME -->`. */
function readmeBlock(name) {
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  const match = new RegExp(`<!-- smoke-package: ${name} -->\\s*\`\`\`js\\n([\\s\\S]*?)\`\`\``).exec(readme);
  assert.ok(match, `README.md has no code block marked <!-- smoke-package: ${name} -->`);
  return match[1];
}

const work = mkdtempSync(join(tmpdir(), 'latticework-smoke-'));
try {
  assert.ok(existsSync(join(root, 'dist/cli/main.js')), 'dist/ is not built: run npm run build:lib');
  // dist/ is already built: pack without running prepare again
  const [packed] = JSON.parse(run(npm, ['pack', '--json', '--ignore-scripts', '--pack-destination', work], root));
  const shipped = packed.files.map((f) => f.path);
  for (const path of shipped) {
    assert.ok(!/^(src\/app|dist-app|test|benchmark)\//.test(path), `the package ships ${path}`);
  }
  for (const needed of ['dist/index.js', 'dist/io/index.js', 'dist/three/index.js', 'dist/cli/main.js', 'bin/ffd.js']) {
    assert.ok(shipped.includes(needed), `the package lacks ${needed}`);
  }
  ok(`${packed.filename}: ${shipped.length} files, ${(packed.size / 1024).toFixed(0)} kB packed, no editor code`);

  const project = join(work, 'project');
  run('mkdir', ['-p', project]);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'smoke', private: true, type: 'module' }));
  // from the local cache when it has everything (CI just ran npm ci), else the registry
  run(npm, ['install', '--prefer-offline', '--no-audit', '--no-fund', '--loglevel=error', join(work, packed.filename)], project);
  const installed = readdirSync(join(project, 'node_modules')).filter((n) => !n.startsWith('.'));
  for (const notNeeded of ['three', 'lil-gui', 'idb-keyval', 'bunny', 'three-subdivide', 'comlink']) {
    assert.ok(!installed.includes(notNeeded), `npm i latticework installed ${notNeeded}`);
  }
  ok(`npm i latticework installs ${installed.sort().join(', ')} (no three, no comlink, no editor packages)`);

  // README block 1: the core
  writeFileSync(join(project, 'library.mjs'), `${readmeBlock('library')}
import assert from 'node:assert/strict';
import { parseLattice as readBack } from 'latticework';
let moved = 0;
for (let i = 0; i < positions.length; i++) if (Math.abs(target.positions[i] - positions[i]) > 1e-4) moved++;
assert.ok(moved > 0, 'no point moved');
assert.ok(target.normals.every(Number.isFinite), 'a normal is not finite');
assert.deepEqual(readBack((await import('node:fs')).readFileSync('bent.json', 'utf8')).getPoint(q), [x, y + 0.3, z]);
console.log(moved);
`);
  const moved = Number(run(process.execPath, ['library.mjs'], project).trim());
  ok(`README library example: ${moved} coordinates moved, bent.json written`);

  // README block 2: io, on a small OBJ with normals and a comment; the CLI must write the same bytes
  const obj = ['# smoke', 'o box', ...Array.from({ length: 27 }, (_, v) => `v ${v % 3 / 2} ${Math.floor(v / 3) % 3 / 2} ${Math.floor(v / 9) / 2}`),
    'vn 0.0000 1.0000 0.0000', 'f 1//1 2//1 5//1', 'f 13//1 14//1 17//1', ''].join('\n');
  writeFileSync(join(project, 'model.obj'), obj);
  writeFileSync(join(project, 'io.mjs'), readmeBlock('io'));
  run(process.execPath, ['io.mjs'], project);
  const bentObj = readFileSync(join(project, 'model-bent.obj'), 'latin1');
  assert.notEqual(bentObj, obj, 'the OBJ did not change');
  assert.equal(bentObj.split('\n').filter((l) => !/^vn? /.test(l)).join('\n'), obj.split('\n').filter((l) => !/^vn? /.test(l)).join('\n'));
  ok('README io example: model-bent.obj deformed, every other line kept');

  const version = run(npx, ['--no-install', 'ffd', '--version'], project).trim();
  assert.equal(version, pkg.version);
  run(npx, ['--no-install', 'ffd', 'deform', '-l', 'bent.json', 'model.obj', '-o', 'cli.obj'], project);
  assert.equal(readFileSync(join(project, 'cli.obj'), 'latin1'), bentObj, 'ffd deform and the io example differ');
  ok(`npx ffd --version: ${version}; ffd deform writes what the io example writes`);
} catch (error) {
  console.error(`smoke-package: FAILED: ${error.stderr || error.message}`);
  process.exitCode = 1;
} finally {
  rmSync(work, { recursive: true, force: true });
}
