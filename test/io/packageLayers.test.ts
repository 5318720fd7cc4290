// What `npm i latticework` ships must run without the editor's packages: the core, io and CLI
// import neither three.js nor editor code, and package.json says so.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = new URL('../../', import.meta.url).pathname;
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));

function sources(dir: string): string[] {
  return readdirSync(join(root, dir), { withFileTypes: true, recursive: true })
    .filter((e) => e.isFile() && e.name.endsWith('.ts'))
    .map((e) => join(e.parentPath, e.name));
}

const specifiers = (file: string): string[] =>
  [...readFileSync(file, 'utf8').matchAll(/(?:from|import)\s*\(?\s*'([^']+)'/g)].map((m) => m[1]);

describe('package layers', () => {
  it.each(['src/core', 'src/io', 'src/cli'])('%s imports no three.js, no editor package and no src/app or src/three', (dir) => {
    const editorOnly = new Set(['three', 'lil-gui', 'idb-keyval', 'bunny', 'three-subdivide']);
    const bad: string[] = [];
    for (const file of sources(dir)) {
      for (const spec of specifiers(file)) {
        if (editorOnly.has(spec) || spec.startsWith('three/') || /(^|\/)(app|three)\//.test(spec)) bad.push(`${file}: ${spec}`);
      }
    }
    expect(bad).toEqual([]);
  });

  it('three is an optional peer, the editor packages are devDependencies, src/app is not shipped', () => {
    expect(pkg.peerDependencies.three).toBeDefined();
    expect(pkg.peerDependenciesMeta.three.optional).toBe(true);
    for (const name of ['three', 'lil-gui', 'idb-keyval', 'bunny', 'three-subdivide']) {
      expect(pkg.dependencies[name], name).toBeUndefined();
      expect(pkg.devDependencies[name], name).toBeDefined();
    }
    expect(pkg.files.some((f: string) => f === 'src' || f.startsWith('src/app'))).toBe(false);
    // every runtime dependency is imported by the shipped code
    const shipped = ['src/core', 'src/io', 'src/cli', 'src/three', 'src/node', 'src/web'].flatMap(sources).flatMap(specifiers);
    for (const name of Object.keys(pkg.dependencies)) expect(shipped.some((s) => s === name || s.startsWith(`${name}/`)), name).toBe(true);
  });
});
