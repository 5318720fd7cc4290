import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Lattice, stringifyLattice } from '../../../src/core/index.js';
import type { EditorDocument } from '../../../src/app/document/document.js';
import { History } from '../../../src/app/document/history.js';
import { applyLatticePatch, decodeHistory, diffLattice, encodeHistory } from '../../../src/app/document/historyCodec.js';

const FRAME = { origin: [0, 0, 0] as [number, number, number], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [[number, number, number], [number, number, number], [number, number, number]] };

function latticeText(counts: [number, number, number], moves: [number, number][]): string {
  const l = new Lattice({ frame: FRAME, counts });
  for (const [i, d] of moves) {
    const p = l.getPoint(i % l.count);
    l.setPoint(i % l.count, [p[0] + d, p[1], p[2] - d]);
  }
  return stringifyLattice(l);
}

function doc(lattice: string, model: EditorDocument['model'] = { kind: 'builtin', name: 'teapot' }): EditorDocument {
  return { model, lattice, subdivision: 0, fit: { oriented: false, padding: 0.05 } };
}

describe('lattice line diff', () => {
  it('round-trips, and a one-point move stores one line', () => {
    const a = latticeText([4, 4, 4], []);
    const b = latticeText([4, 4, 4], [[21, 0.25]]);
    const patch = diffLattice(a, b);
    expect('lines' in patch && patch.lines.length).toBe(1);
    expect(applyLatticePatch(a, patch)).toBe(b);
    expect(diffLattice(a, a)).toEqual({ lines: [] });
  });

  it('stores a structure change whole', () => {
    const a = latticeText([4, 4, 4], []);
    const b = latticeText([5, 4, 4], []);
    expect(diffLattice(a, b)).toEqual({ text: b });
  });

  it('property: applyLatticePatch(a, diffLattice(a, b)) === b', () => {
    const counts = fc.constantFrom<[number, number, number]>([2, 2, 2], [4, 4, 4], [3, 5, 2]);
    const moves = fc.array(fc.tuple(fc.nat(200), fc.double({ min: -2, max: 2, noNaN: true })), { maxLength: 12 });
    fc.assert(fc.property(counts, moves, counts, moves, (ca, ma, cb, mb) => {
      const a = latticeText(ca, ma), b = latticeText(cb, mb);
      return applyLatticePatch(a, diffLattice(a, b)) === b;
    }));
  });
});

describe('history encode/decode', () => {
  it('decodes to exactly the recorded steps (done and undone), model refs kept by identity', () => {
    const bytes = new ArrayBuffer(16);
    const file = { kind: 'file' as const, name: 'scene.glb', bytes };
    const docs = [
      doc(latticeText([4, 4, 4], [])),
      doc(latticeText([4, 4, 4], [[5, 0.1]])),
      doc(latticeText([4, 4, 4], [[5, 0.1], [9, -0.3]])),
      doc(latticeText([6, 4, 4], [])),
      doc(latticeText([4, 4, 4], []), file),
      doc(latticeText([4, 4, 4], [[1, 0.5]]), file),
    ];
    const h = new History<EditorDocument>();
    for (let i = 1; i < docs.length; i++) h.record(`step ${i}`, docs[i - 1]!, docs[i]!);
    h.undo();
    h.undo();
    const current = docs[3]!;
    const steps = h.steps();
    const decoded = decodeHistory(current, encodeHistory(current, steps));
    expect(decoded).toEqual(steps);
    expect((decoded.undone[0]!.after.model as typeof file).bytes).toBe(bytes);
  });

  it('stays small: 50 one-point moves of a 16x16x16 lattice cost far less than one snapshot each', () => {
    const h = new History<EditorDocument>();
    let prev = doc(latticeText([16, 16, 16], []));
    const moves: [number, number][] = [];
    for (let i = 0; i < 50; i++) {
      moves.push([i * 37, 0.01 * (i + 1)]);
      const next = doc(latticeText([16, 16, 16], moves));
      h.record(`move ${i}`, prev, next);
      prev = next;
    }
    const encoded = JSON.stringify(encodeHistory(prev, h.steps()));
    expect(prev.lattice.length).toBeGreaterThan(100_000);
    expect(encoded.length).toBeLessThan(prev.lattice.length / 4);
    expect(decodeHistory(prev, JSON.parse(encoded)).done).toEqual(h.steps().done);
  });

  it('drops the oldest steps beyond the budget, keeping the newest exact', () => {
    const h = new History<EditorDocument>();
    const sizes: [number, number, number][] = [[4, 4, 4], [5, 4, 4], [6, 4, 4], [7, 4, 4], [8, 4, 4]];
    for (let i = 1; i < sizes.length; i++) h.record(`res ${i}`, doc(latticeText(sizes[i - 1]!, [])), doc(latticeText(sizes[i]!, [])));
    const current = doc(latticeText([8, 4, 4], []));
    const budget = 1.5 * current.lattice.length;
    const decoded = decodeHistory(current, encodeHistory(current, h.steps(), budget));
    expect(decoded.done.length).toBeGreaterThan(0);
    expect(decoded.done.length).toBeLessThan(4);
    expect(decoded.done).toEqual(h.steps().done.slice(4 - decoded.done.length));
  });

  it('rejects a malformed record', () => {
    const current = doc(latticeText([2, 2, 2], []));
    expect(() => decodeHistory(current, { version: 2 } as never)).toThrow(/version 1/);
    expect(() => decodeHistory(current, { version: 1, done: [{ label: 'x', before: {}, after: {} }], undone: [] } as never)).toThrow(/missing/);
  });
});

describe('HistoryCodec cache', () => {
  it('a second encode after one more step gives what a fresh codec gives', async () => {
    const { HistoryCodec } = await import('../../../src/app/document/historyCodec.js');
    const codec = new HistoryCodec();
    const h = new History<EditorDocument>();
    let prev = doc(latticeText([4, 4, 4], []));
    const moves: [number, number][] = [];
    for (let i = 0; i < 6; i++) {
      moves.push([i * 7, 0.1]);
      const next = doc(latticeText([4, 4, 4], moves));
      h.record(`m${i}`, prev, next);
      prev = next;
      if (i === 3) codec.encode(prev, h.steps());
    }
    h.undo();
    const current = h.steps().undone[0]!.before;
    expect(codec.encode(current, h.steps())).toEqual(new HistoryCodec().encode(current, h.steps()));
    expect(codec.decode(current, codec.encode(current, h.steps()))).toEqual(h.steps());
  });
});
