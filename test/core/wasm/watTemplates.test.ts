import { readFile } from 'node:fs/promises';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';

const script = pathToFileURL(fileURLToPath(new URL('../../../scripts/build-wasm.mjs', import.meta.url))).href;
const build = (await import(script)) as { expandTemplates(text: string): string; WAT_PATH: string };

describe('wat templates (build-wasm.mjs)', () => {
  it('expands a body per @expand line, in place, with plain and %-parameters', () => {
    const text = [
      ';; @template f S LOAD',
      '(func (export "f{{S}}") {{LOAD:(local.get $o)}})',
      ';; @end',
      '(a)',
      ';; @expand f  | %',
      '(b)',
      ';; @expand f 32 | (f64.promote_f32 %)',
    ].join('\n');
    expect(build.expandTemplates(text)).toBe([
      '(a)',
      '(func (export "f") (local.get $o))',
      '(b)',
      '(func (export "f32") (f64.promote_f32 (local.get $o)))',
    ].join('\n'));
  });

  it('refuses an unknown template, a wrong number of values and a body without @end', () => {
    expect(() => build.expandTemplates(';; @expand g 1')).toThrow(/@expand g \(line 1\) before its @template/);
    expect(() => build.expandTemplates(';; @template f A B\nx\n;; @end\n;; @expand f 1')).toThrow(/1 values for 2 parameters/);
    expect(() => build.expandTemplates(';; @template f A\nx')).toThrow(/has no ;; @end/);
  });

  it('gives tensorKernels.wat its f32 variants from the f64 templates (no placeholder left, each export once)', async () => {
    const wat = build.expandTemplates(await readFile(build.WAT_PATH, 'utf8'));
    expect(wat).not.toMatch(/^\s*;; @(template|expand|end)\b/m);
    const code = wat.split('\n').map((line) => line.replace(/;;.*$/, '')).join('\n');
    expect(code).not.toContain('{{');
    for (const name of ['cubicWeights', 'cubicWeights32', 'finish', 'finish32', 'finishRows', 'finishRows32']) {
      expect(wat.split(`(export "${name}")`).length, name).toBe(2);
    }
  });
});
