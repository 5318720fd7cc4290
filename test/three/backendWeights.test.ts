// The three.js backends and weights / falloff: the CPU one honours them, the GPU one refuses them (until its shader has them).
import { describe, expect, it } from 'vitest';
import { FfdBinding } from '../../src/core/index.js';
import { CpuDeformBackend, GpuDeformBackend } from '../../src/three/index.js';
import { pointsAround, randomLattice, rng } from '../core/helpers.js';

describe('backends with weights and falloff', () => {
  it('CpuDeformBackend binds with weights: the core weighted binding, bit for bit', () => {
    const random = rng(9);
    const lattice = randomLattice(random, [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'keep');
    const pts = pointsAround(lattice, random, 100, 0.1);
    const weights = { weights: Float32Array.from({ length: 100 }, () => random()), strength: 0.6 };
    const got = new Float32Array(300), want = new Float32Array(300);
    new CpuDeformBackend().bind(lattice, pts, undefined, undefined, weights).evaluate(lattice, { positions: got });
    FfdBinding.bind(lattice, pts, undefined, weights).evaluate(lattice, { positions: want });
    expect(Buffer.from(got.buffer).equals(Buffer.from(want.buffer))).toBe(true);
  });

  it('GpuDeformBackend refuses weights and falloff lattices instead of drawing them wrong', () => {
    const random = rng(10);
    const lattice = randomLattice(random, [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const pts = pointsAround(lattice, random, 10);
    expect(() => new GpuDeformBackend().bind(lattice, pts, undefined, undefined, { strength: 0.5 })).toThrow(/weights: not on the GPU backend yet/);
    const fade = lattice.with({ outside: 'falloff', falloff: { distance: 0.3 } });
    expect(() => new GpuDeformBackend().bind(fade, pts)).toThrow(/outside "falloff": not on the GPU backend yet/);
  });
});
