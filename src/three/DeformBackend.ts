import { FfdBinding, type DeformTarget, type Lattice } from '../core/index.js';

/**
 * Where the deformation runs. The editor talks to this interface only, so a GPU path (vertex shader or
 * compute) can replace the CPU one later without touching the app. A binding is tied to the lattice's
 * frame, counts, bases and outside mode; after changing any of those, bind again.
 */
export interface DeformBinding {
  readonly count: number;
  /** Full evaluation into the target. */
  evaluate(lattice: Lattice, target: DeformTarget): void;
  /** Only `changed` control points moved since the last evaluate/update into this target. */
  update(lattice: Lattice, changed: ArrayLike<number>, target: DeformTarget): void;
  /** Finds what changed since the last call and does the cheapest correct thing; returns how many points changed. */
  sync(lattice: Lattice, target: DeformTarget): number;
  dispose(): void;
}

export interface DeformBackend {
  readonly name: string;
  bind(lattice: Lattice, restPositions: ArrayLike<number>, restNormals?: ArrayLike<number>): DeformBinding;
}

class CpuDeformBinding implements DeformBinding {
  private binding: FfdBinding | null;
  readonly count: number;

  constructor(binding: FfdBinding) {
    this.binding = binding;
    this.count = binding.count;
  }

  private get live(): FfdBinding {
    if (!this.binding) throw new Error('DeformBinding used after dispose()');
    return this.binding;
  }

  evaluate(lattice: Lattice, target: DeformTarget): void {
    this.live.evaluate(lattice, target);
  }

  update(lattice: Lattice, changed: ArrayLike<number>, target: DeformTarget): void {
    this.live.update(lattice, changed, target);
  }

  sync(lattice: Lattice, target: DeformTarget): number {
    return this.live.sync(lattice, target);
  }

  /** Frees the core binding's kernel memory; safe to call twice. */
  dispose(): void {
    this.binding?.dispose();
    this.binding = null;
  }
}

/** The core's FfdBinding on the main thread. */
export class CpuDeformBackend implements DeformBackend {
  readonly name = 'cpu';

  bind(lattice: Lattice, restPositions: ArrayLike<number>, restNormals?: ArrayLike<number>): DeformBinding {
    return new CpuDeformBinding(FfdBinding.bind(lattice, restPositions, restNormals));
  }
}
