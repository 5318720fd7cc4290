import { describe, expect, it, vi } from 'vitest';
import { FfdBinding, fitLattice } from '../../src/core/index.js';
import { CpuDeformBackend } from '../../src/three/DeformBackend.js';

describe('CpuDeformBackend', () => {
  it('DeformBinding.dispose disposes the core binding (its kernel memory), once, and the binding is unusable after', () => {
    const spy = vi.spyOn(FfdBinding.prototype, 'dispose');
    const positions = Float64Array.of(0, 0, 0, 1, 1, 1, 0.5, 0.2, 0.9);
    const lattice = fitLattice(positions, { counts: [3, 3, 3] });
    const binding = new CpuDeformBackend().bind(lattice, positions);
    binding.evaluate(lattice, { positions: new Float32Array(9) });
    binding.dispose();
    binding.dispose();
    expect(spy).toHaveBeenCalledTimes(1);
    expect(() => binding.evaluate(lattice, { positions: new Float32Array(9) })).toThrow();
    spy.mockRestore();
  });
});
