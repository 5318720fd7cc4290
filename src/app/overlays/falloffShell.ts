import * as THREE from 'three';
import type { Lattice } from '../../core/index.js';
import { grownFrame } from '../shared/latticeEdits.js';

/** The 12 edges of the unit cube, as corner indices (bit 0 = s, bit 1 = t, bit 2 = u). */
const EDGES = [0, 1, 2, 3, 4, 5, 6, 7, 0, 2, 1, 3, 4, 6, 5, 7, 0, 4, 1, 5, 2, 6, 3, 7];

/**
 * The outside falloff's reach, drawn faintly while its distance slider moves: the lattice box grown by
 * the distance along each axis (beyond it the falloff mode leaves points untouched).
 */
export class FalloffShell extends THREE.LineSegments<THREE.BufferGeometry, THREE.LineBasicMaterial> {
  private hideTimer: ReturnType<typeof setTimeout> | undefined;

  constructor() {
    super(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x9fd4ff, transparent: true, opacity: 0.35, depthWrite: false }));
    this.name = 'falloff shell';
    this.visible = false;
    this.renderOrder = 2;
    this.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * EDGES.length), 3));
  }

  /** Shows the shell of `lattice` grown by `distance`; `hideAfterMs`: hides it again after that long. */
  show(lattice: Lattice, distance: number, hideAfterMs?: number): void {
    const { origin, axes } = grownFrame(lattice, distance);
    const pos = this.geometry.getAttribute('position') as THREE.BufferAttribute;
    EDGES.forEach((corner, i) => {
      for (let c = 0; c < 3; c++) {
        pos.array[3 * i + c] = origin[c]! + (corner & 1 ? axes[0][c]! : 0) + (corner & 2 ? axes[1][c]! : 0) + (corner & 4 ? axes[2][c]! : 0);
      }
    });
    pos.needsUpdate = true;
    this.geometry.computeBoundingSphere();
    this.visible = true;
    clearTimeout(this.hideTimer);
    if (hideAfterMs !== undefined) this.hideTimer = setTimeout(() => { this.visible = false; this.onHidden?.(); }, hideAfterMs);
  }

  /** Called when a timed hide happened (the view redraws). */
  onHidden: (() => void) | undefined;

  override dispose(): void {
    clearTimeout(this.hideTimer);
    this.geometry.dispose();
    this.material.dispose();
  }
}
