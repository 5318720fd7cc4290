import * as THREE from 'three';
import { localToWorld, shapeKey, type Lattice, type Vec3 } from '../core/index.js';
import { CpuDeformBackend, type DeformBackend, type DeformBinding } from './DeformBackend.js';
import { createDiscTexture } from './pointSprite.js';

/**
 * The seed's "evaluation points": a regular (spans+1)^3 grid in lattice-local (s,t,u) space, pushed through
 * the deformation so you can see how the space itself bends. Bound once per lattice structure; each update
 * is an incremental sync.
 */
export class EvaluationPointsHelper extends THREE.Points {
  private spansValue: Vec3 = [16, 16, 16];
  private readonly backend: DeformBackend;
  private binding: DeformBinding | null = null;
  private key = '';
  private readonly disc: THREE.DataTexture;

  constructor(spans: number | Vec3 = 16, backend: DeformBackend = new CpuDeformBackend()) {
    const disc = createDiscTexture(16);
    super(
      new THREE.BufferGeometry(),
      new THREE.PointsMaterial({
        color: 0xd94dff, size: 4, sizeAttenuation: false, map: disc, alphaTest: 0.5,
        transparent: true, depthTest: false, depthWrite: false,
      }),
    );
    this.disc = disc;
    this.name = 'EvaluationPointsHelper';
    this.backend = backend;
    this.renderOrder = 999;
    this.frustumCulled = false;
    this.spansValue = typeof spans === 'number' ? [spans, spans, spans] : [...spans];
  }

  get spans(): Vec3 {
    return [...this.spansValue];
  }

  set spans(value: number | Vec3) {
    const s: Vec3 = typeof value === 'number' ? [value, value, value] : [...value];
    for (const v of s) if (!(Number.isInteger(v) && v >= 1 && v <= 64)) throw new RangeError(`eval spans must be 1..64, got ${v}`);
    this.spansValue = s;
    this.key = ''; // rebind on next update
  }

  get pointCount(): number {
    const [a, b, c] = this.spansValue;
    return (a + 1) * (b + 1) * (c + 1);
  }

  /** Grid positions at rest (world), (s,t,u) = (i/sx, j/sy, k/sz), flat index (i*(sy+1)+j)*(sz+1)+k. */
  restGrid(lattice: Lattice): Float32Array {
    const [sx, sy, sz] = this.spansValue;
    const out = new Float32Array(3 * this.pointCount);
    let o = 0;
    for (let i = 0; i <= sx; i++)
      for (let j = 0; j <= sy; j++)
        for (let k = 0; k <= sz; k++) {
          const p = localToWorld(lattice.frame, [i / sx, j / sy, k / sz]);
          out[o++] = p[0];
          out[o++] = p[1];
          out[o++] = p[2];
        }
    return out;
  }

  update(lattice: Lattice): void {
    const key = shapeKey(lattice) + this.spansValue.join(',');
    const pos = this.geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
    if (key !== this.key || !pos || !this.binding) {
      this.key = key;
      const rest = this.restGrid(lattice);
      this.binding?.dispose();
      this.binding = this.backend.bind(lattice, rest);
      const attr = new THREE.BufferAttribute(new Float32Array(rest.length), 3);
      this.geometry.dispose();
      this.geometry = new THREE.BufferGeometry();
      this.geometry.setAttribute('position', attr);
      this.binding.evaluate(lattice, { positions: attr.array as Float32Array });
      attr.needsUpdate = true;
      return;
    }
    this.binding.sync(lattice, { positions: pos.array as Float32Array });
    pos.needsUpdate = true;
  }

  override dispose(): void {
    this.binding?.dispose();
    this.binding = null;
    this.geometry.dispose();
    (this.material as THREE.Material).dispose();
    this.disc.dispose();
  }
}
