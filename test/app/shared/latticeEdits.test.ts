import { describe, expect, it } from 'vitest';
import { fitLattice, Lattice, type Vec3 } from '../../../src/core/index.js';
import {
  applyMirror, centroid, changeBasis, changeResolution, copyPoints, gatherPoints, mirrorPoint, moveControlPoints,
  resetLattice, transformPoints, transformWeighted, transformWholeLattice,
} from '../../../src/app/shared/latticeEdits.js';
import { documentDiff, sameDocument, type EditorDocument } from '../../../src/app/document/document.js';
import { fromSavedState, toSavedState } from '../../../src/app/autosave/autosave.js';
import { DEFAULT_VIEW } from '../../../src/app/viewStyle/viewSettings.js';

function box(): Lattice {
  return new Lattice({ frame: { origin: [-1, -2, -3], axes: [[2, 0, 0], [0, 4, 0], [0, 0, 6]] }, counts: [4, 4, 4] });
}

function samplePoints(): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i < 50; i++) out.push([-1 + 2 * ((i * 0.37) % 1), -2 + 4 * ((i * 0.61) % 1), -3 + 6 * ((i * 0.83) % 1)]);
  return out;
}

describe('point edits', () => {
  it('moves points and mirrors the counterpart through the middle plane', () => {
    const l = box();
    const idx = l.index(0, 1, 2);
    const written = moveControlPoints(l, [idx], [0.1, 0.2, 0.3], 0);
    const m = l.index(3, 1, 2);
    expect(written).toEqual([idx, m]);
    const p = l.getPoint(idx);
    const q = l.getPoint(m);
    // x is mirrored about the frame's middle (x = 0), y and z copied
    expect(q[0]).toBeCloseTo(-p[0], 12);
    expect(q[1]).toBeCloseTo(p[1], 12);
    expect(q[2]).toBeCloseTo(p[2], 12);
    expect(mirrorPoint(l.frame, [0.5, 0, 0], 1)).toEqual([0.5, 0, 0].map((v, i) => (i === 1 ? 0 : v)));
  });

  it('leaves counterparts alone when both sides are selected', () => {
    const l = box();
    const a = l.index(0, 0, 0);
    const b = l.index(3, 0, 0);
    expect(applyMirror(l, [a, b], 0)).toEqual([]);
  });

  it('transforms selected points from their start positions (rotation about the centroid)', () => {
    const l = box();
    const sel = [l.index(0, 0, 0), l.index(3, 0, 0)];
    const start = gatherPoints(l, sel);
    const c = centroid(l, sel)!;
    // 180 degrees about z through the centroid, column-major
    const m = [-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 2 * c[0], 2 * c[1], 0, 1];
    transformPoints(l, sel, start, m, null);
    expect(l.getPoint(sel[0]!)[0]).toBeCloseTo(start[3]!, 12);
    expect(l.getPoint(sel[1]!)[0]).toBeCloseTo(start[0]!, 12);
  });
});

describe('structure edits keep the shape', () => {
  it('resolution change (resample) keeps the deformation within tolerance', () => {
    const l = box();
    moveControlPoints(l, [l.index(1, 2, 1), l.index(2, 3, 3)], [0.3, -0.2, 0.4]);
    const pts = samplePoints();
    const before = pts.map((p) => l.evaluate(p));
    for (const counts of [[6, 5, 7], [8, 8, 8]] as Vec3[]) {
      const r = changeResolution(l, counts);
      expect([...r.counts]).toEqual(counts);
      pts.forEach((p, n) => {
        const e = r.evaluate(p);
        for (let c = 0; c < 3; c++) expect(e[c]).toBeCloseTo(before[n]![c]!, 6);
      });
    }
  });

  it('basis change goes through resample and changes only the chosen axis', () => {
    const l = box();
    const r = changeBasis(l, 'bspline', 1);
    expect(r.basis).toEqual(['bernstein', 'bspline', 'bernstein']);
    expect(changeBasis(l, 'linear', 'all').basis).toEqual(['linear', 'linear', 'linear']);
  });

  it('reset returns a regular lattice without touching the original', () => {
    const l = box();
    moveControlPoints(l, [5], [1, 1, 1]);
    const r = resetLattice(l);
    expect(r.isRest()).toBe(true);
    expect(l.isRest()).toBe(false);
  });

  it('whole-lattice transform moves frame and points together (rest lattice stays rest)', () => {
    const l = box();
    const t = [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]; // scale x by 2, then move +5 x
    const r = transformWholeLattice(l, t);
    expect(r.frame.origin).toEqual([3, -2, -3]);
    expect(r.frame.axes[0]).toEqual([4, 0, 0]);
    expect(r.isRest()).toBe(true);
  });

  it('copyPoints reports exactly the indices that differ', () => {
    const a = box();
    const b = box();
    moveControlPoints(b, [3, 9], [0.1, 0, 0]);
    expect(copyPoints(a, b)).toEqual([3, 9]);
    expect(copyPoints(a, b)).toEqual([]);
  });
});

describe('bases on a cylinder or sphere', () => {
  it('"all" B-spline keeps the axes the shape fixes (solid radial, sphere polar) and the model\'s shape', () => {
    const pts = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 2];
    const cyl = fitLattice(pts, { shape: 'cylinder', counts: [4, 8, 4] });
    expect(changeBasis(cyl, 'bspline', 'all').basis).toEqual(['bernstein', 'bspline', 'bspline']);
    expect(changeBasis(cyl, 'linear', 'all').basis).toEqual(['linear', 'bspline', 'linear']);
    const sph = fitLattice(pts, { shape: 'sphere', counts: [4, 8, 4], basis: ['linear', 'bspline', 'catmull-rom'] });
    expect(changeBasis(sph, 'bspline', 'all').basis).toEqual(['linear', 'bspline', 'catmull-rom']);
    // a box takes any
    expect(changeBasis(fitLattice(pts, { counts: [4, 4, 4] }), 'bspline', 'all').basis).toEqual(['bspline', 'bspline', 'bspline']);
  });
});

describe('document', () => {
  it('diffs model vs lattice changes and round-trips through SavedState', () => {
    const l = fitLattice([0, 0, 0, 1, 1, 1, 2, 0, 1]);
    const doc: EditorDocument = { model: { kind: 'builtin', name: 'bunny', detail: 5000 }, lattice: JSON.stringify(l.counts), subdivision: 1, fit: { oriented: true, padding: 0.1 } };
    expect(documentDiff(doc, { ...doc, lattice: 'x' })).toEqual({ model: false, lattice: true });
    expect(documentDiff(doc, { ...doc, subdivision: 2 })).toEqual({ model: true, lattice: true });
    const saved = toSavedState(doc, DEFAULT_VIEW);
    expect(saved.model).toEqual({ kind: 'builtin', name: 'bunny' });
    const back = fromSavedState(saved);
    expect(back.doc).toEqual(doc);
    expect(back.view).toEqual(DEFAULT_VIEW);
  });

  it('locks are part of the document (a lock is an undo step) and survive SavedState; older saves have none', () => {
    const doc: EditorDocument = { model: { kind: 'builtin', name: 'teapot' }, lattice: '{}', subdivision: 0, fit: { oriented: false, padding: 0.05 } };
    const locked = { ...doc, locks: '0100' };
    expect(sameDocument(doc, locked)).toBe(false);
    expect(sameDocument(doc, { ...doc, locks: '' })).toBe(true);
    expect(fromSavedState(toSavedState(locked, DEFAULT_VIEW)).doc).toEqual(locked);
    expect(fromSavedState(toSavedState(doc, DEFAULT_VIEW)).doc).toEqual(doc);
    expect('locks' in fromSavedState(toSavedState(doc, DEFAULT_VIEW)).doc).toBe(false);
  });
});

describe('transformWeighted', () => {
  it('with no weights equals transformPoints (the slow plain path) and with weights lerps each point', () => {
    const l = fitLattice([0, 0, 0, 1, 1, 1, 2, 0, 1]);
    const a = l.clone(), b = l.clone();
    const m = [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0.1, 0.2, 0.3, 1];
    const idx = [0, 5, 17];
    transformPoints(a, idx, gatherPoints(l, idx), m, null);
    transformWeighted(b, idx, Float64Array.from(l.points), m);
    expect(Array.from(b.points)).toEqual(Array.from(a.points));
    const w = new Float64Array(l.count).fill(0.5);
    const c = l.clone();
    transformWeighted(c, [5], Float64Array.from(l.points), m, { weights: w });
    const full = a.getPoint(5), start = l.getPoint(5);
    c.getPoint(5).forEach((v, k) => expect(v).toBeCloseTo(start[k]! + 0.5 * (full[k]! - start[k]!), 12));
  });
});

describe('outside falloff edits', () => {
  it('switching to falloff starts at a quarter of the shortest edge, smooth; back to keep drops it', async () => {
    const { Lattice } = await import('../../../src/core/index.js');
    const { changeOutside, grownFrame } = await import('../../../src/app/shared/latticeEdits.js');
    const l = new Lattice({ frame: { origin: [1, 2, 3], axes: [[2, 0, 0], [0, 4, 0], [0, 0, 8]] }, counts: [2, 2, 2] });
    const f = changeOutside(l, 'falloff');
    expect(f.falloff).toEqual({ distance: 0.5, curve: 'smooth' });
    expect(changeOutside(f, 'keep').falloff).toBeUndefined();
    // the shell: every face pushed out by d along its normal
    const g = grownFrame(l, 0.5);
    expect(g.origin).toEqual([0.5, 1.5, 2.5]);
    expect(g.axes).toEqual([[3, 0, 0], [0, 5, 0], [0, 0, 9]]);
  });
});
