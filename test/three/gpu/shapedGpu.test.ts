// The GPU backend's CPU half for cylinders and spheres: the encoded attribute, the tied texture, the program key.
import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, type Frame, type LatticeShapeInput } from '../../../src/core/index.js';
import { GpuDeformBackend } from '../../../src/three/index.js';
import { deformationGlsl, programKey, shapeOf } from '../../../src/three/backends/gpu/deformGlsl.js';
import { DisplacementTexture } from '../../../src/three/backends/gpu/DisplacementTexture.js';
import { encodeBernstein, encodeLocal, encodeLocalCoordinates } from '../../../src/three/backends/gpu/localAttribute.js';
import { rng } from '../../core/helpers.js';

const frame: Frame = { origin: [0.5, -0.2, 0.1], axes: [[1.2, 0.1, 0], [-0.1, 1.1, 0.05], [0, 0, 2]] };

function points(n: number, seed: number): Float32Array {
  const random = rng(seed), out = new Float32Array(3 * n);
  for (let i = 0; i < out.length; i++) out[i] = random() * 4 - 2;
  // on the axis (frame units a = b = 0) and next to the seam (b = ±0, a > 0)
  out.set([0.5, -0.2, 0.7, 1.7, -0.08, 0.5, 1.7, -0.1000001, 0.5], 0);
  return out;
}

describe('GPU backend, cylinder and sphere lattices', () => {
  it('encodes the core binding\'s shaped (s,t,u): t·n on the periodic angular axis, with ⌊t·n⌋ kept below n', () => {
    for (const shape of ['cylinder', 'sphere', { kind: 'cylinder', span: 2 }] as LatticeShapeInput[]) {
      const lattice = new Lattice({ frame, counts: [3, 6, 4], shape, basis: ['bernstein', 'bspline', 'catmull-rom'], outside: 'extend' });
      const rest = points(400, 3);
      const core = FfdBinding.bind(lattice, rest).localCoordinates;
      const encoded = encodeLocalCoordinates(new Float32Array(rest.length), lattice, rest);
      const scaleT = typeof shape === 'string' ? 6 : 5;
      for (let p = 0; p < 400; p++) {
        expect(encoded[3 * p]).toBe(encodeBernstein(core[3 * p]!));
        expect(encoded[3 * p + 1]).toBe(encodeLocal(core[3 * p + 1]!, scaleT));
        expect(encoded[3 * p + 2]).toBe(encodeLocal(core[3 * p + 2]!, 3));
        if (typeof shape === 'string') expect(Math.floor(encoded[3 * p + 1]!)).toBeLessThan(6);
      }
    }
  });

  it('holds the tied displacements: one moved axis or pole point moves its group\'s texels, through update too', () => {
    for (const shape of ['cylinder', 'sphere'] as const) {
      const lattice = new Lattice({ frame, counts: [3, 5, 4], shape });
      const texture = new DisplacementTexture(lattice.frame, lattice.counts, lattice.shape);
      texture.setAll(lattice);
      const q = lattice.index(0, 2, 0);
      const p = lattice.getPoint(q);
      lattice.setPoint(q, [p[0] + 0.5, p[1] - 0.25, p[2] + 1]);
      texture.update(lattice, [q]);
      const d = lattice.displacements();
      for (let e = 0; e < lattice.count; e++) for (let c = 0; c < 3; c++) expect(texture.texels[4 * e + c]).toBe(Math.fround(d[3 * e + c]!));
      // the whole group carries the mean, not just the point moved: a cylinder's axis ring (i = 0, k = 0),
      // a solid sphere's centre shell (i = 0, every j and k)
      const group = shape === 'cylinder' ? 5 : 20;
      expect(texture.texels[4 * lattice.index(0, 4, 0)]).toBe(Math.fround(0.5 / group));
      lattice.setPoint(q, p);
      expect(texture.sync(lattice)).toBe(group);
      expect(Array.from(texture.texels).every((v) => v === 0)).toBe(true);
    }
  });

  it('keys the program by the shape; a box keeps its key and GLSL', () => {
    const box = new Lattice({ frame, counts: [3, 6, 4], basis: ['catmull-rom', 'bspline', 'linear'] });
    const keys = [box, box.with({ shape: 'cylinder' }), box.with({ shape: { kind: 'cylinder', inner: 0.25 } }),
      box.with({ shape: { kind: 'cylinder', span: 3 } }), box.with({ shape: 'sphere' })].map((l) => programKey(shapeOf(l)));
    expect(keys[0]).toBe('ffd:3x6x4:catmull-rom,bspline,linear:keep');
    expect(new Set(keys).size).toBe(keys.length);
    expect(deformationGlsl(shapeOf(box))).not.toContain('ffdShapeDual');
    expect(deformationGlsl(shapeOf(box.with({ shape: 'sphere' })))).toContain('% 6');
  });

  it('binds a cylinder or sphere in every outside mode, the falloff with the shaped shell', () => {
    for (const shape of ['cylinder', 'sphere'] as const) {
      for (const outside of ['keep', 'extend', 'falloff'] as const) {
        const lattice = new Lattice({ frame, counts: [3, 6, 3], shape, outside, ...(outside === 'falloff' ? { falloff: { distance: 1 } } : {}) });
        const binding = new GpuDeformBackend().bind(lattice, points(10, 1));
        expect(binding.glsl).toContain('ffdShapeDual');
        // the shaped shell's distance (R·ρ·span arcs, not the box's ffdAxes·offset)
        if (outside === 'falloff') expect(binding.glsl).toContain('float la = R * rho *');
        binding.dispose();
      }
    }
  });
});
