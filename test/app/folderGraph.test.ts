import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

// The editor's rooms (src/app folders, src/app itself counted as one) form floors: a folder imports only
// folders below it. Read folder by folder, the import graph has no two-way pair and no cycle.
const ROOT = resolve('src/app');
const MAX_LINES = 400;

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sourceFiles(path) : path.endsWith('.ts') ? [path] : [];
  });
}

/** Static imports and re-exports, dynamic `import('./x')`, and worker URLs `new URL('./x', import.meta.url)`. */
const SPECIFIER = /(?:import|export)\s[^'"]*?from\s*['"](\.[^'"]+)['"]|import\(\s*['"](\.[^'"]+)['"]\s*\)|new URL\(\s*['"](\.[^'"]+)['"]\s*,\s*import\.meta\.url/g;

const folderOf = (path: string) => relative(ROOT, dirname(path)) || '.';

/** folder -> folder it imports -> the imports that make the edge ("file → specifier"). */
function folderEdges(): Map<string, Map<string, string[]>> {
  const edges = new Map<string, Map<string, string[]>>();
  for (const file of sourceFiles(ROOT)) {
    for (const m of readFileSync(file, 'utf8').matchAll(SPECIFIER)) {
      const spec = m[1] ?? m[2] ?? m[3]!;
      const target = resolve(dirname(file), spec);
      if (!target.startsWith(ROOT + '/')) continue;
      const from = folderOf(file);
      const to = folderOf(target);
      if (from === to) continue;
      const out = edges.get(from) ?? new Map<string, string[]>();
      edges.set(from, out);
      out.set(to, [...(out.get(to) ?? []), `${relative(ROOT, file)} → ${spec}`]);
    }
  }
  return edges;
}

/** Strongly connected components with more than one folder (Tarjan). */
function cycles(edges: Map<string, Map<string, string[]>>): string[][] {
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const found: string[][] = [];
  let next = 0;
  const visit = (v: string): void => {
    index.set(v, next);
    low.set(v, next++);
    stack.push(v);
    onStack.add(v);
    for (const w of edges.get(v)?.keys() ?? []) {
      if (!index.has(w)) { visit(w); low.set(v, Math.min(low.get(v)!, low.get(w)!)); }
      else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) === index.get(v)) {
      const component: string[] = [];
      let w: string;
      do { w = stack.pop()!; onStack.delete(w); component.push(w); } while (w !== v);
      if (component.length > 1) found.push(component.sort());
    }
  };
  for (const v of edges.keys()) if (!index.has(v)) visit(v);
  return found;
}

describe('src/app folders', () => {
  const edges = folderEdges();

  it('sees the imports it checks (the composition root imports rooms)', () => {
    expect(edges.get('.')?.size ?? 0).toBeGreaterThan(5);
  });

  it('has no pair of folders importing each other', () => {
    const pairs: string[] = [];
    for (const [a, out] of edges) {
      for (const [b, imports] of out) {
        const back = edges.get(b)?.get(a);
        if (a < b && back) pairs.push(`${a} <-> ${b}\n  ${[...imports, ...back].join('\n  ')}`);
      }
    }
    expect(pairs.join('\n')).toBe('');
  });

  it('has no cycle of folders', () => {
    const report = cycles(edges).map((component) => {
      const inside = component.flatMap((a) => component.flatMap((b) => edges.get(a)?.get(b) ?? []));
      return `${component.join(', ')}\n  ${inside.join('\n  ')}`;
    });
    expect(report.join('\n')).toBe('');
  });

  it(`has no source file over ${MAX_LINES} lines`, () => {
    const long = sourceFiles(ROOT)
      .map((file) => ({ file: relative(ROOT, file), lines: readFileSync(file, 'utf8').split('\n').length - 1 }))
      .filter((f) => f.lines > MAX_LINES)
      .map((f) => `${f.file}: ${f.lines} lines`);
    expect(long).toEqual([]);
  });

  it('keeps editor.ts, the composition root, at 250 lines or fewer', () => {
    expect(readFileSync(join(ROOT, 'editor.ts'), 'utf8').split('\n').length - 1).toBeLessThanOrEqual(250);
  });
});
