import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const src = fileURLToPath(new URL('../../src/', import.meta.url));

/** The packages a module reaches through its static imports (what a bundler follows), by walking src/. */
function reachedPackages(entry: string): Set<string> {
  const packages = new Set<string>();
  const seen = new Set<string>();
  const stack = [resolve(src, entry)];
  while (stack.length) {
    const file = stack.pop()!;
    if (seen.has(file)) continue;
    seen.add(file);
    const text = readFileSync(file, 'utf8');
    // static `import ... from 'x'`, `export ... from 'x'` and `import 'x'` (not `import type`, erased)
    const specs = [
      ...text.matchAll(/^(?:import|export)\s+(?!type\b)(?:[^'"]*?\sfrom\s+)?['"]([^'"]+)['"]/gm),
      ...text.matchAll(/\bimport\(\s*['"]([^'"]+)['"]\s*\)/g), // a bundler follows these too (a chunk of their own)
    ];
    for (const m of specs) {
      const spec = m[1]!;
      if (!spec.startsWith('.')) {
        if (!spec.startsWith('node:')) packages.add(spec.startsWith('@') ? spec.split('/').slice(0, 2).join('/') : spec.split('/')[0]!);
        continue;
      }
      const target = join(dirname(file), spec).replace(/\.js$/, '.ts');
      expect(existsSync(target), `${file} imports ${spec}`).toBe(true);
      stack.push(target);
    }
  }
  return packages;
}

describe('what the entry points pull in', () => {
  it('latticework (the core) imports no package at all', () => {
    expect([...reachedPackages('index.ts')]).toEqual([]);
  });

  it('latticework/io imports gltf-transform only: not the CLI\'s, the pools\' or three', () => {
    expect([...reachedPackages('io/index.ts')].sort()).toEqual(['@gltf-transform/core', '@gltf-transform/extensions']);
  });

  it('latticework/node and latticework/web import their pool package only', () => {
    expect([...reachedPackages('node/index.ts')]).toEqual(['piscina']);
    expect([...reachedPackages('web/index.ts')]).toEqual(['comlink']);
  });
});
