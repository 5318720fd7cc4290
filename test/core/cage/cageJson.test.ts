import { describe, expect, it } from 'vitest';
import { cageFromPair, parseCage, stringifyCage, type CageDocument } from '../../../src/core/cage/cageJson.js';
import { ffdErrorMessage } from '../ffdErrorMessage.js';
import { icosphere } from './cages.js';

function doc(): CageDocument {
  const cage = icosphere(1);
  return { cage, posed: cage.vertices.map((x, i) => x + 0.01 * Math.sin(i)), coordinates: 'green' };
}

describe('cage file (latticework/cage)', () => {
  it('round-trips rest, posed, faces and the coordinate kind exactly', () => {
    const d = doc();
    const back = parseCage(stringifyCage(d));
    expect(back.coordinates).toBe('green');
    expect(Array.from(back.cage.vertices)).toEqual(Array.from(d.cage.vertices));
    expect(Array.from(back.posed)).toEqual(Array.from(d.posed));
    expect(Array.from(back.cage.triangles)).toEqual(Array.from(d.cage.triangles));
  });

  it('fans polygon faces, takes posed = rest and mvc when absent', () => {
    const text = JSON.stringify({ format: 'latticework/cage', version: 1, rest: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
      faces: [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]] });
    const d = parseCage(text);
    expect(d.coordinates).toBe('mvc');
    expect(d.cage.triangles.length).toBe(36);
    expect(Array.from(d.posed)).toEqual(Array.from(d.cage.vertices));
  });

  it('names the key that is wrong, and the cage problem', () => {
    const json = JSON.parse(stringifyCage(doc()));
    const bad = (change: (j: Record<string, unknown>) => void) => { const j = structuredClone(json); change(j); return ffdErrorMessage(() => parseCage(JSON.stringify(j), 'c.json')); };
    expect(ffdErrorMessage(() => parseCage('{', 'c.json'))).toMatch(/^c\.json: not valid JSON/);
    expect(bad((j) => { j.format = 'x'; })).toBe('c.json: format: expected "latticework/cage", got "x"');
    expect(bad((j) => { j.version = 2; })).toBe('c.json: version: this reader knows version 1, got 2');
    expect(bad((j) => { j.coordinates = 'harmonic'; })).toBe('c.json: coordinates: expected "mvc" or "green", got "harmonic"');
    expect(bad((j) => { (j.rest as unknown[][])[3][1] = 'a'; })).toBe('c.json: rest[3][1]: expected a finite number, got "a"');
    expect(bad((j) => { (j.posed as unknown[]).pop(); })).toMatch(/^c\.json: posed: 41 vertices, the cage has 42/);
    expect(bad((j) => { (j.faces as number[][])[2][0] = 99; })).toBe('c.json: faces[2][0]: expected a vertex index from 0 to 41, got 99');
    expect(bad((j) => { (j.faces as unknown[]).pop(); })).toMatch(/^c\.json: the cage is not closed: edge/);
  });

  it('pairs a rest and a posed cage only with the same topology', () => {
    const a = icosphere(1), b = icosphere(1);
    expect(cageFromPair(a, b, 'mvc').cage.triangles.length).toBe(a.triangles.length);
    const swapped = { vertices: b.vertices, triangles: b.triangles.slice() };
    [swapped.triangles[4], swapped.triangles[5]] = [swapped.triangles[5], swapped.triangles[4]];
    expect(ffdErrorMessage(() => cageFromPair(a, swapped, 'mvc', { rest: 'R.obj', posed: 'P.obj' }))).toMatch(/^P\.obj: face 1 differs: R\.obj has vertices .*, this one .*: the two cages must have the same topology/);
    expect(ffdErrorMessage(() => cageFromPair(a, icosphere(2), 'mvc', { rest: 'R.obj', posed: 'P.obj' }))).toMatch(/^P\.obj: 162 vertices, R\.obj has 42/);
  });
});
