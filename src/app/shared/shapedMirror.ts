import { localToWorld, worldToLocal, type Lattice, type Vec3 } from '../../core/index.js';
import { collapsedGroups } from '../../core/shape/tiedRings.js';

/**
 * Mirror editing on a cylinder or sphere: across the plane that holds the axis (a sphere's pole axis)
 * and the θ = 0 direction, θ ↦ −θ; on a partial span across the span's middle, θ ↦ span − θ. A
 * counterpart is on the same ring and layer (same i and k): j ↔ (n − j) mod n on a full turn (rest
 * angles 2πj/n), j ↔ n − 1 − j on a partial span (span·j/(n − 1)). Pure: no three.js.
 */
export function shapedMirrorIndex(lattice: Lattice, index: number): number {
  const [, ny, nz] = lattice.counts;
  const i = Math.floor(index / (ny * nz)), j = Math.floor(index / nz) % ny, k = index % nz;
  const partial = lattice.shape.kind === 'cylinder' && lattice.shape.span < 2 * Math.PI;
  const m = partial ? ny - 1 - j : (ny - j) % ny;
  return (i * ny + m) * nz + k;
}

/** The mirror of world point p: in frame units (a, b) reflected across the line at the mirror angle, c kept. */
export function shapedMirrorPoint(lattice: Lattice, p: Vec3): Vec3 {
  const [a, b, c] = worldToLocal(lattice.frame, p);
  const shape = lattice.shape;
  // twice the mirror angle: 0 on a full turn (b ↦ −b), the span on a partial one
  const twice = shape.kind === 'cylinder' && shape.span < 2 * Math.PI ? shape.span : 0;
  if (twice === 0) return localToWorld(lattice.frame, [a, -b, c]);
  const cos = Math.cos(twice), sin = Math.sin(twice);
  return localToWorld(lattice.frame, [a * cos + b * sin, a * sin - b * cos, c]);
}

/**
 * The points that are their own counterpart whatever their index says: the tied groups (the axis, a
 * pole, the centre lie in the mirror plane and move as one point).
 */
export function selfMirrored(lattice: Lattice): Set<number> {
  return lattice.shape.kind === 'box' ? new Set() : new Set(collapsedGroups(lattice.shape, lattice.counts).flat());
}
