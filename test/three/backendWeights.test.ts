// The three.js backends and weights / falloff: both honour them. The GPU backend's CPU shape (evaluate) is the
// core's weighted result; its shader is checked against the core in test/browser/gpuAgreement.test.ts.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { FfdBinding, type BindWeights } from '../../src/core/index.js';
import { CpuDeformBackend, GpuDeformBackend } from '../../src/three/index.js';
import { programKey, shapeOf, WEIGHT_ATTRIBUTE } from '../../src/three/backends/gpu/deformGlsl.js';
import { pointsAround, randomLattice, rng } from '../core/helpers.js';

function same(a: Float32Array, b: Float32Array): boolean {
  return Buffer.from(a.buffer).equals(Buffer.from(b.buffer));
}

describe('backends with weights and falloff', () => {
  it('CpuDeformBackend binds with weights: the core weighted binding, bit for bit', () => {
    const random = rng(9);
    const lattice = randomLattice(random, [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'keep');
    const pts = pointsAround(lattice, random, 100, 0.1);
    const weights = { weights: Float32Array.from({ length: 100 }, () => random()), strength: 0.6 };
    const got = new Float32Array(300), want = new Float32Array(300);
    new CpuDeformBackend().bind(lattice, pts, undefined, undefined, weights).evaluate(lattice, { positions: got });
    FfdBinding.bind(lattice, pts, undefined, weights).evaluate(lattice, { positions: want });
    expect(same(got, want)).toBe(true);
  });

  it('GpuDeformBackend binds weights and falloff lattices; its CPU shape is the core weighted one, bit for bit', () => {
    const random = rng(10);
    const base = randomLattice(random, [3, 4, 3], ['bernstein', 'bspline', 'catmull-rom'], 'extend');
    const fade = base.with({ outside: 'falloff', falloff: { distance: 0.3, curve: 'linear' } });
    const pts = pointsAround(fade, random, 200, 0.4);
    const weights: BindWeights = { weights: Float32Array.from({ length: 200 }, () => random()), strength: 0.8, invertWeights: true };
    for (const [lattice, w] of [[base, weights], [fade, undefined], [fade, weights], [base, { strength: 0.5 }]] as const) {
      const got = new Float32Array(600), want = new Float32Array(600);
      new GpuDeformBackend().bind(lattice, pts, undefined, undefined, w).evaluate(lattice, { positions: got });
      FfdBinding.bind(lattice, pts, undefined, w).evaluate(lattice, { positions: want });
      expect(same(got, want)).toBe(true);
    }
  });

  it('GpuDeformBackend checks weights as the core does (count, range)', () => {
    const random = rng(11);
    const lattice = randomLattice(random, [3, 3, 3], ['bernstein', 'bernstein', 'bernstein'], 'keep');
    const pts = pointsAround(lattice, random, 10);
    expect(() => new GpuDeformBackend().bind(lattice, pts, undefined, undefined, { weights: new Float32Array(9) })).toThrow(/weights: expected 10 weights/);
    expect(() => new GpuDeformBackend().bind(lattice, pts, undefined, undefined, { weights: new Float32Array(10).fill(1.5) })).toThrow(/weights: point 0 has weight 1.5/);
  });

  it('program keys: plain shapes keep their key; weights, strength and the falloff curve each get their own', () => {
    const random = rng(12);
    const lattice = randomLattice(random, [3, 3, 3], ['bernstein', 'bspline', 'linear'], 'keep');
    expect(programKey(shapeOf(lattice))).toBe('ffd:3x3x3:bernstein,bspline,linear:keep');
    const keys = new Set([
      programKey(shapeOf(lattice)), programKey(shapeOf(lattice, 'vertex')), programKey(shapeOf(lattice, 'strength')),
      programKey(shapeOf(lattice.with({ outside: 'falloff', falloff: { distance: 1, curve: 'smooth' } }))),
      programKey(shapeOf(lattice.with({ outside: 'falloff', falloff: { distance: 1, curve: 'linear' } }))),
    ]);
    expect(keys.size).toBe(5);
  });

  it('setWeights: strength, invert and new weights without a new program; only the weight attribute is re-sent', () => {
    const random = rng(13);
    const lattice = randomLattice(random, [4, 4, 4], ['bspline', 'bspline', 'bspline'], 'extend', 0.3);
    const geometry = new THREE.BufferGeometry();
    const pts = new Float32Array(pointsAround(lattice, random, 150, 0.2));
    geometry.setAttribute('position', new THREE.BufferAttribute(pts, 3));
    const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial());
    const w1 = Float32Array.from({ length: 150 }, () => random()), w2 = Float32Array.from({ length: 150 }, () => random());
    const binding = new GpuDeformBackend().bind(lattice, pts, undefined, undefined, { weights: w1 });
    binding.shader.attach(mesh);
    const material = mesh.material, key = binding.key;
    const attribute = geometry.getAttribute(WEIGHT_ATTRIBUTE) as THREE.BufferAttribute;
    expect(Array.from(attribute.array)).toEqual(Array.from(w1));
    const version = attribute.version, positionVersion = (geometry.getAttribute('position') as THREE.BufferAttribute).version;
    const next: BindWeights = { weights: w2, strength: 0.4, invertWeights: true };
    expect(binding.setWeights(next)).toBe(true);
    expect(mesh.material).toBe(material);
    expect(binding.key).toBe(key);
    expect(geometry.getAttribute(WEIGHT_ATTRIBUTE)).toBe(attribute);
    expect(Array.from(attribute.array)).toEqual(Array.from(w2));
    expect(attribute.version).toBe(version + 1);
    expect((geometry.getAttribute('position') as THREE.BufferAttribute).version).toBe(positionVersion);
    expect(binding.uniforms.ffdStrength.value).toBe(0.4);
    expect(binding.uniforms.ffdInvertWeights.value).toBe(true);
    // the CPU shape follows the new weights
    const got = new Float32Array(450), want = new Float32Array(450);
    binding.evaluate(lattice, { positions: got });
    FfdBinding.bind(lattice, pts, undefined, next).evaluate(lattice, { positions: want });
    expect(same(got, want)).toBe(true);
    // a weights program shows strength alone too (weights of one); a plain or strength program cannot show weights
    expect(binding.setWeights({ strength: 0.5 })).toBe(true);
    expect(Array.from(attribute.array).every((w) => w === 1)).toBe(true);
    expect(binding.uniforms.ffdInvertWeights.value).toBe(false);
    binding.evaluate(lattice, { positions: got });
    FfdBinding.bind(lattice, pts, undefined, { strength: 0.5 }).evaluate(lattice, { positions: want });
    expect(same(got, want)).toBe(true);
    const plain = new GpuDeformBackend().bind(lattice, pts), strong = new GpuDeformBackend().bind(lattice, pts, undefined, undefined, { strength: 2 });
    expect(plain.setWeights({ strength: 0.5 })).toBe(false);
    expect(strong.setWeights({ weights: w1 })).toBe(false);
    expect(strong.setWeights({ strength: 1 })).toBe(true);
    expect(strong.uniforms.ffdStrength.value).toBe(1);
    binding.shader.detach(mesh);
    expect(geometry.getAttribute(WEIGHT_ATTRIBUTE)).toBeUndefined();
  });

  it('the bounds hold every deformed point with falloff and with strength above 1', () => {
    const random = rng(14);
    for (const [outside, strength] of [['falloff', 1], ['falloff', 2.5], ['extend', 3], ['keep', 1.7]] as const) {
      const base = randomLattice(random, [4, 3, 4], ['bspline', 'catmull-rom', 'bernstein'], 'extend', 0.6);
      const lattice = outside === 'falloff' ? base.with({ outside, falloff: { distance: 0.8 } }) : base.with({ outside });
      const pts = new Float32Array(pointsAround(lattice, random, 3000, 0.8));
      const weights = { weights: Float32Array.from({ length: 3000 }, () => random()), strength };
      const binding = new GpuDeformBackend().bind(lattice, pts, undefined, undefined, weights);
      binding.update(lattice, [0], { positions: new Float32Array(0) }); // what a drag step does: the bounds follow
      const out = new Float64Array(pts.length);
      FfdBinding.bind(lattice, pts, undefined, weights).evaluate(lattice, { positions: out });
      const slack = binding.bounds.clone().expandByScalar(1e-6);
      const v = new THREE.Vector3();
      let outsideBox = 0;
      for (let p = 0; p < out.length; p += 3) if (!slack.containsPoint(v.fromArray(out, p))) outsideBox++;
      expect(outsideBox, `${outside}, strength ${strength}`).toBe(0);
    }
  });
});
