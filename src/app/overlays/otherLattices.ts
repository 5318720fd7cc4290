import * as THREE from 'three';
import type { Lattice } from '../../core/index.js';

/**
 * The lattices other than the active one, drawn faintly (their grid lines, no points): they are not edited
 * until made active, but show where they are and how they bend the objects bound to them.
 */
export class OtherLattices extends THREE.Group {
  private readonly material = new THREE.LineBasicMaterial({ color: 0x8fa3b8, transparent: true, opacity: 0.3, depthWrite: false });

  constructor() {
    super();
    this.name = 'other lattices';
  }

  /** Redraws `lattices` (all of them: there are few, and each has at most 16³ points). */
  update(lattices: readonly Lattice[]): void {
    for (const c of [...this.children]) { (c as THREE.LineSegments).geometry.dispose(); this.remove(c); }
    for (const l of lattices) this.add(new THREE.LineSegments(gridLines(l), this.material));
  }

  override dispose(): void {
    this.update([]);
    this.material.dispose();
  }
}

/** Segments between neighbouring control points along each axis. */
function gridLines(l: Lattice): THREE.BufferGeometry {
  const [nx, ny, nz] = l.counts;
  const out: number[] = [];
  const push = (a: number, b: number) => out.push(...l.getPoint(a), ...l.getPoint(b));
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let k = 0; k < nz; k++) {
    const p = l.index(i, j, k);
    if (i + 1 < nx) push(p, l.index(i + 1, j, k));
    if (j + 1 < ny) push(p, l.index(i, j + 1, k));
    if (k + 1 < nz) push(p, l.index(i, j, k + 1));
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(out, 3));
  return g;
}
