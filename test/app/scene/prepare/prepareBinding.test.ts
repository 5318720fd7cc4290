import { describe, expect, it } from 'vitest';
import { fitLattice, parseLattice, stringifyLattice } from '../../../../src/core/index.js';
import { prepareBinding } from '../../../../src/app/scene/prepare/prepareBinding.js';
import { encodeLocalCoordinates } from '../../../../src/three/backends/gpu/localAttribute.js';

const points = Float32Array.from({ length: 3 * 500 }, (_, i) => Math.sin(12.9898 * (i + 1)) * (1 + (i % 3)));

describe('prepareBinding (the bind-preparation worker)', () => {
  it('fits as fitLattice does and encodes each mesh against the lattice as the page parses it', () => {
    const fit = { counts: [4, 4, 4] as [number, number, number], padding: 0.05, oriented: true };
    const out = prepareBinding({ positions: points, meshVertices: [200, 300], lattice: fit, encode: true });
    expect(out.lattice).toBe(stringifyLattice(fitLattice(points, fit)));
    const lattice = parseLattice(out.lattice);
    expect(out.local).toHaveLength(2);
    expect(Array.from(out.local![0]!)).toEqual(Array.from(encodeLocalCoordinates(new Float32Array(600), lattice, points.subarray(0, 600))));
    expect(Array.from(out.local![1]!)).toEqual(Array.from(encodeLocalCoordinates(new Float32Array(900), lattice, points.subarray(600))));
  });

  it('keeps a given lattice text, and encodes nothing for a CPU backend', () => {
    const text = stringifyLattice(fitLattice(points, { counts: [3, 5, 2], basis: 'bspline' }));
    const out = prepareBinding({ positions: points, meshVertices: [500], lattice: text, encode: false });
    expect(out).toEqual({ lattice: text, local: null });
  });
});
