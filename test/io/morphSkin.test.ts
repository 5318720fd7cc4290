// The optional "lattice as a skin" export: checked with the Khronos validator and against the core
// through the glTF skinning formula v' = Σ wⱼ · (global(jointⱼ) · IBMⱼ) · v, sampled like an engine.
import { describe, expect, it } from 'vitest';
import { createAnimation, type BasisKind, type LatticeAnimation } from '../../src/core/index.js';
import { readGltfPositions } from '../../src/io/index.js';
import { addLatticeSkin } from '../../src/io/latticeSkin.js';
import { coreMeshAt, randomMotion, roundTrip, skinnedAt, sphereDocument, validateGlb } from './morphFixtures.js';

function withBasis(animation: LatticeAnimation, basis: BasisKind): LatticeAnimation {
  return createAnimation({ lattice: animation.shape.with({ basis }), interpolation: animation.interpolation, fps: animation.fps, keys: animation.keys });
}

describe('lattice as a skin (optional export)', () => {
  it.each<[BasisKind, 4 | 8, boolean]>([['linear', 8, true], ['bernstein', 8, false], ['bspline', 8, false], ['linear', 4, false]])(
    '%s basis, %s influences: validator-clean; exact: %s (error reported)', async (basis, influences, exact) => {
      const doc = sphereDocument(14, 18);
      const rest = readGltfPositions(doc);
      const animation = withBasis(randomMotion(rest, 3, 'smooth', 9), basis);
      const report = addLatticeSkin(doc, animation, { influences });
      const { bytes, doc: back } = await roundTrip(doc);
      const issues = await validateGlb(bytes);
      expect(issues.messages.filter((m) => m.severity === 0)).toEqual([]);
      let worst = 0;
      const last = animation.keys[2].time;
      for (let s = 0; s <= 20; s++) {
        const t = (s / 20) * last, core = coreMeshAt(animation, rest, t), skinned = skinnedAt(back, t);
        for (let e = 0; e < core.length; e++) worst = Math.max(worst, Math.abs(core[e] - skinned[e]));
      }
      const lo = [0, 1, 2].map((c) => Math.min(...rest.filter((_, e) => e % 3 === c)));
      const hi = [0, 1, 2].map((c) => Math.max(...rest.filter((_, e) => e % 3 === c)));
      const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
      console.log(`[lattice skin] ${basis}, ${influences} influences: ${report.joints} joints, ${report.truncated}/${report.vertices} vertices truncated, position error ${(worst / diagonal).toExponential(2)} of the diagonal`);
      if (exact) {
        expect(report.truncated).toBe(0);
        expect(worst / diagonal).toBeLessThan(1e-5);
      } else {
        expect(report.truncated).toBeGreaterThan(0);
        expect(worst / diagonal).toBeGreaterThan(1e-6); // truncation shows, and is reported above
      }
    });

  it('refuses Catmull–Rom (negative weights)', () => {
    const doc = sphereDocument();
    expect(() => addLatticeSkin(doc, withBasis(randomMotion(readGltfPositions(doc), 2, 'linear'), 'catmull-rom'))).toThrow(/^basis: catmull-rom/);
  });
});
