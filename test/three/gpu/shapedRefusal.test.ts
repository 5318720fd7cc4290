// The GPU shader evaluates box lattices only: a cylinder or sphere is refused at bind, not drawn as a box.
import { describe, expect, it } from 'vitest';
import { FfdError, Lattice } from '../../../src/core/index.js';
import { GpuDeformBackend } from '../../../src/three/index.js';

describe('GpuDeformBackend and shaped lattices', () => {
  it('refuses a cylinder or sphere with a one-line FfdError naming the shape', () => {
    const frame = { origin: [0, 0, 0] as [number, number, number], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as [[number, number, number], [number, number, number], [number, number, number]] };
    for (const shape of ['cylinder', 'sphere'] as const) {
      const lattice = new Lattice({ frame, counts: [3, 6, 3], shape });
      let error: unknown;
      try { new GpuDeformBackend().bind(lattice, new Float32Array([0.1, 0.2, 0.3])); } catch (e) { error = e; }
      expect(error).toBeInstanceOf(FfdError);
      expect((error as Error).message).toBe(`shape "${shape}": not on the GPU backend yet; use the CPU backend`);
    }
  });
});
