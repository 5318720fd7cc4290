import { describe, expect, it } from 'vitest';
import { Lattice, type Vec3 } from '../../../src/core/index.js';
import type { Axis } from '../../../src/app/shared/latticeEdits.js';
import { PointEditor } from '../../../src/app/pointEdit/pointEditor.js';

function setup(mirror: Axis | null = null) {
  const lattice = new Lattice({ counts: [3, 3, 3], frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0, 2, 0], [0, 0, 2]] } });
  const moved: number[][] = [];
  const finished: string[] = [];
  const changed: boolean[] = [];
  const editor = new PointEditor({
    lattice: () => lattice,
    mirrorAxis: () => mirror,
    moved: (indices) => moved.push([...indices]),
    finish: (label, didChange) => { finished.push(label); changed.push(didChange); return 1.5; },
  });
  return { lattice, moved, finished, changed, editor };
}

const translate = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];

describe('PointEditor', () => {
  it('tells finish whether the edit changed a point: a drag and a move did; a cancel, a no-op drag and a locked move did not', () => {
    const { lattice, changed, editor } = setup();
    const i = lattice.index(1, 1, 1);
    editor.begin([i]);
    editor.preview(translate(0.2, 0, 0));
    editor.end('Move points');
    editor.begin([i]);
    editor.preview(translate(0.2, 0, 0));
    editor.cancel();
    editor.begin([i]);
    editor.preview(translate(1e-12, 0, 0)); // a click on the gizmo: float noise
    editor.end('Move points');
    editor.move([i], [0, 0.1, 0]);
    expect(changed).toEqual([true, false, false, true]);
  });

  it('a move along a locked axis changes nothing and says so', () => {
    const lattice = new Lattice({ counts: [2, 2, 2], frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] } });
    const changed: boolean[] = [];
    const editor = new PointEditor({
      lattice: () => lattice, mirrorAxis: () => null, locks: () => new Uint8Array(8).fill(0b111),
      moved: () => {}, finish: (_label, didChange) => { changed.push(didChange); return 0; },
    });
    editor.move([3], [0.5, 0, 0]);
    expect(changed).toEqual([false]);
  });

  it('a drag sets points to their start positions times the matrix and reports exactly what it wrote', () => {
    const { lattice, moved, finished, editor } = setup();
    const i = lattice.index(1, 1, 1);
    const start = lattice.getPoint(i);
    editor.begin([i]);
    expect(editor.active).toBe(true);
    editor.preview(translate(0.1, 0, 0));
    editor.preview(translate(0.3, 0.2, 0)); // from the start, not cumulative
    expect(lattice.getPoint(i)).toEqual([start[0] + 0.3, start[1] + 0.2, start[2]]);
    expect(moved).toEqual([[i], [i]]);
    expect(finished).toEqual([]);
    editor.end('Move points');
    expect(editor.active).toBe(false);
    expect(finished).toEqual(['Move points']);
    editor.end('again'); // no drag, no second step
    editor.preview(translate(1, 1, 1));
    expect(finished).toEqual(['Move points']);
    expect(lattice.getPoint(i)).toEqual([start[0] + 0.3, start[1] + 0.2, start[2]]);
  });

  it('previewPoints sets each point to its own target (tools that do not move by one matrix)', () => {
    const { lattice, moved, finished, editor } = setup(0);
    const a = lattice.index(0, 1, 1), b = lattice.index(1, 0, 0);
    editor.previewPoints([9, 9, 9]); // no drag: ignored
    expect(moved).toEqual([]);
    editor.begin([a, b]);
    expect(() => editor.previewPoints([1, 2, 3])).toThrow(/1 positions for 2 points/);
    editor.previewPoints([-0.5, 1, 1, 1, 0.25, 0]);
    expect(lattice.getPoint(a)).toEqual([-0.5, 1, 1]);
    expect(lattice.getPoint(b)).toEqual([1, 0.25, 0]);
    expect(moved).toEqual([[a, b, lattice.index(2, 1, 1)]]); // b is on the mirror plane: its own counterpart
    expect(lattice.getPoint(lattice.index(2, 1, 1))[0]).toBeCloseTo(2.5, 12);
    editor.end('Surface drag');
    expect(finished).toEqual(['Surface drag']);
  });

  it('mirror editing reports the counterparts too', () => {
    const { lattice, moved, editor } = setup(0);
    const i = lattice.index(0, 1, 1);
    const counterpart = lattice.index(2, 1, 1);
    editor.begin([i]);
    editor.preview(translate(-0.25, 0, 0));
    expect(moved).toEqual([[i, counterpart]]);
    expect(lattice.getPoint(counterpart)[0]).toBeCloseTo(2.25, 12);
  });

  it('move is one step through the same path; moveCentroidTo moves by the centroid offset, not at all when there', () => {
    const { lattice, moved, finished, editor } = setup();
    const a = lattice.index(0, 0, 0), b = lattice.index(2, 0, 0);
    expect(editor.move([a, b], [0, 0.5, 0])).toBe(1.5);
    expect(moved).toEqual([[a, b]]);
    expect(finished).toEqual(['Move points']);
    editor.moveCentroidTo([a, b], [1, 1.5, 0]);
    const target: Vec3 = [1, 1.5, 0];
    const c = [0, 1, 2].map((k) => (lattice.getPoint(a)[k]! + lattice.getPoint(b)[k]!) / 2);
    expect(c).toEqual(target);
    expect(finished).toEqual(['Move points', 'Move selection (numeric)']);
    editor.moveCentroidTo([a, b], target);
    editor.moveCentroidTo([], [5, 5, 5]);
    expect(finished.length).toBe(2);
  });
});

describe('PointEditor: weights, pivots, locks, cancel, no-op', () => {
  function withLocks(locks: Uint8Array | null) {
    const lattice = new Lattice({ counts: [3, 3, 3], frame: { origin: [0, 0, 0], axes: [[2, 0, 0], [0, 2, 0], [0, 0, 2]] } });
    const finished: string[] = [];
    const moved: number[][] = [];
    const editor = new PointEditor({
      lattice: () => lattice, mirrorAxis: () => null, locks: () => locks,
      moved: (i) => moved.push([...i]), finish: (label) => { finished.push(label); return 0; },
    });
    return { lattice, finished, moved, editor };
  }
  const t = (x: number, y: number, z: number) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1];

  it('proportional weights move neighbours by w times the full displacement; weight 1 exactly', () => {
    const { lattice, editor, moved } = withLocks(null);
    const w = new Float64Array(lattice.count);
    w[0] = 1; w[1] = 0.25;
    const p0 = lattice.getPoint(0), p1 = lattice.getPoint(1), p2 = lattice.getPoint(2);
    editor.begin([0], { weights: w });
    editor.preview(t(0.5, 0, 0));
    expect(lattice.getPoint(0)).toEqual([p0[0] + 0.5, p0[1], p0[2]]);
    expect(lattice.getPoint(1)).toEqual([p1[0] + 0.125, p1[1], p1[2]]);
    expect(lattice.getPoint(2)).toEqual(p2);
    expect(moved.at(-1)).toEqual([0, 1]);
    // a smaller radius mid-drag: the old neighbour goes back
    editor.setWeights(null);
    editor.preview(t(0.5, 0, 0));
    expect(lattice.getPoint(1)).toEqual(p1);
    editor.end('Grab');
  });

  it('individual pivots: each point gets the pivot translation, so rotate/scale about the pivot leave points put', () => {
    const { lattice, editor } = withLocks(null);
    const a = lattice.index(0, 0, 0), b = lattice.index(2, 2, 2);
    const pa = lattice.getPoint(a), pb = lattice.getPoint(b);
    const scale2about111 = [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, -1, -1, -1, 1];
    editor.begin([a, b]);
    editor.preview(scale2about111, [1, 1, 1]);
    expect(lattice.getPoint(a)).toEqual(pa);
    expect(lattice.getPoint(b)).toEqual(pb);
    editor.preview(t(0.5, 0, 0), [1, 1, 1]);
    expect(lattice.getPoint(a)).toEqual([pa[0] + 0.5, pa[1], pa[2]]);
    editor.cancel();
  });

  it('locked axes keep their start value through preview, move and mirror-free edits', () => {
    const locks = new Uint8Array(27);
    locks[13] = 1 | 4; // x and z of the centre point
    const { lattice, editor } = withLocks(locks);
    const p = lattice.getPoint(13);
    editor.begin([13]);
    editor.preview(t(0.3, 0.2, 0.1));
    expect(lattice.getPoint(13)).toEqual([p[0], p[1] + 0.2, p[2]]);
    editor.end('Move');
    editor.move([13], [1, 1, 1]);
    expect(lattice.getPoint(13)).toEqual([p[0], p[1] + 1.2, p[2]]);
  });

  it('cancel restores the exact start; a drag that changed only float noise restores it too', () => {
    const { lattice, editor, finished } = withLocks(null);
    const before = Float64Array.from(lattice.points);
    editor.begin([4, 5]);
    editor.preview(t(0.1, 0.2, 0.3));
    editor.cancel();
    expect(Array.from(lattice.points)).toEqual(Array.from(before));
    expect(editor.active).toBe(false);
    editor.begin([13]);
    editor.preview([1 + 2e-9, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(lattice.points[39]).not.toBe(before[39]);
    editor.end('Scale points');
    expect(Array.from(lattice.points)).toEqual(Array.from(before));
    expect(finished).toEqual(['Cancel', 'Scale points']); // the host's commit then records nothing (same document)
  });
});
