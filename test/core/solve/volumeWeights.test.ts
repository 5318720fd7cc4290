// VolumeKeeper with per-vertex weights and the falloff outside mode: its volume is the weighted mesh's,
// and its correction moves the control points along ∂V/∂P, checked against central differences of a plain volume.
import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, VolumeKeeper, type BindWeights } from '../../../src/core/index.js';
import { rng } from '../helpers.js';
import { icosphere } from './meshes.js';

/** Enclosed volume of the mesh deformed by the core's weighted binding (Σ a·(b×c) / 6). */
function plainVolume(lattice: Lattice, rest: Float64Array, index: Uint32Array, weights: BindWeights | undefined): number {
  const p = new Float64Array(rest.length);
  FfdBinding.bind(lattice, rest, undefined, weights).evaluate(lattice, { positions: p });
  let sum = 0;
  for (let t = 0; t < index.length; t += 3) {
    const a = 3 * index[t]!, b = 3 * index[t + 1]!, c = 3 * index[t + 2]!;
    sum += p[a]! * (p[b + 1]! * p[c + 2]! - p[b + 2]! * p[c + 1]!) + p[a + 1]! * (p[b + 2]! * p[c]! - p[b]! * p[c + 2]!)
      + p[a + 2]! * (p[b]! * p[c + 1]! - p[b + 1]! * p[c]!);
  }
  return sum / 6;
}

/** ∂V/∂P by central differences (V is a cubic in each coordinate: the error is h²/6 of its third derivative). */
function gradientByDifferences(lattice: Lattice, rest: Float64Array, index: Uint32Array, weights: BindWeights | undefined): Float64Array {
  const h = 1e-4, P = Float64Array.from(lattice.points), g = new Float64Array(P.length), probe = lattice.clone();
  for (let i = 0; i < P.length; i++) {
    const q = Float64Array.from(P);
    q[i] = P[i]! + h; probe.setPoints(q);
    const up = plainVolume(probe, rest, index, weights);
    q[i] = P[i]! - h; probe.setPoints(q);
    g[i] = (up - plainVolume(probe, rest, index, weights)) / (2 * h);
  }
  return g;
}

/** 1 − |cos| of the angle between a and b (the step goes either way along the gradient). */
function misalignment(a: Float64Array, b: Float64Array): number {
  let ab = 0, aa = 0, bb = 0;
  for (let i = 0; i < a.length; i++) { ab += a[i]! * b[i]!; aa += a[i]! * a[i]!; bb += b[i]! * b[i]!; }
  return 1 - Math.abs(ab) / Math.sqrt(aa * bb);
}

describe('VolumeKeeper with weights and falloff', () => {
  const sphere = icosphere(2, 0.6);
  // a box smaller than the sphere: its outer part lies in the falloff shell (or outside a keep box)
  const frame = { origin: [-0.4, -0.45, -0.4] as [number, number, number], axes: [[0.8, 0, 0], [0, 0.9, 0], [0, 0, 0.8]] as [[number, number, number], [number, number, number], [number, number, number]] };
  const random = rng(3);
  const w = Float64Array.from({ length: sphere.positions.length / 3 }, () => random());
  const cases: [string, Lattice, BindWeights | undefined][] = [
    ['keep, no weights', new Lattice({ frame, counts: [4, 4, 4], basis: 'bspline', outside: 'keep' }), undefined],
    ['falloff smooth', new Lattice({ frame, counts: [4, 4, 4], basis: 'bspline', outside: 'falloff', falloff: { distance: 0.3 } }), undefined],
    ['falloff linear, bernstein', new Lattice({ frame, counts: [3, 4, 3], basis: 'bernstein', outside: 'falloff', falloff: { distance: 0.25, curve: 'linear' } }), undefined],
    ['extend, weights × 0.7', new Lattice({ frame, counts: [4, 4, 4], basis: 'bspline', outside: 'extend' }), { weights: w, strength: 0.7 }],
    ['falloff, inverted weights', new Lattice({ frame, counts: [4, 4, 4], basis: 'catmull-rom', outside: 'falloff', falloff: { distance: 0.3 } }), { weights: w, invertWeights: true }],
  ];
  it.each(cases)('%s: the weighted volume, and a correction along ∂V/∂P that restores it', (_name, lattice, weights) => {
    const keeper = new VolumeKeeper(lattice, sphere.positions, sphere.index, { weights, maxIterations: 1 });
    const p = Float64Array.from(lattice.points);
    for (let i = 0; i < p.length; i++) p[i] += 0.1 * (random() - 0.5);
    lattice.setPoints(p);
    expect(keeper.volume(lattice)).toBeCloseTo(plainVolume(lattice, sphere.positions, sphere.index, weights), 12);
    const g = gradientByDifferences(lattice, sphere.positions, sphere.index, weights);
    const result = keeper.correct(lattice);
    expect(result.iterations).toBe(1);
    // every point is free and unweighted: the step is μ·∂V/∂P
    const step = Float64Array.from(lattice.points, (x, i) => x - p[i]!);
    expect(misalignment(step, g)).toBeLessThan(1e-9);
    expect(Math.abs(plainVolume(lattice, sphere.positions, sphere.index, weights) - keeper.targetVolume) / keeper.targetVolume).toBeLessThan(1e-6);
  });
});
