import * as THREE from 'three';
import { FfdError, type Lattice, type Vec3 } from '../../../core/index.js';

/** Above this share of changed control points one whole upload beats many row pieces. */
const PARTIAL_LIMIT = 0.25;

/**
 * The control-point displacements P − P⁰ of one lattice as an RGBA32F DataTexture (16 bytes a point; three.js
 * sub-uploads only RGBA). Texel (j·nz + k, i) holds point (i,j,k), so texel index = the lattice's flat index q
 * and a changed point is the range [4q, 4q+4) of the data: a drag step sends only those texels
 * (texture.addUpdateRange → texSubImage2D of one row piece; three.js merges neighbours in a row).
 * Displacements are computed in float64 (lattice.displacements) and rounded once.
 */
export class DisplacementTexture {
  readonly texture: THREE.DataTexture;
  readonly counts: Vec3;
  /** Component-wise bounds of the displacements uploaded last (for the bounding volumes). */
  readonly min = new Float64Array(3);
  readonly max = new Float64Array(3);
  private readonly data: Float32Array;
  private readonly current: Float64Array;
  /** What the texture data holds, in float64, to find changes exactly as the core's sync does. */
  private readonly applied: Float64Array;
  private uploaded = false;
  private filled = false;

  constructor(counts: Vec3) {
    const [nx, ny, nz] = counts;
    this.counts = [nx, ny, nz];
    const n = nx * ny * nz;
    this.data = new Float32Array(4 * n);
    this.current = new Float64Array(3 * n);
    this.applied = new Float64Array(3 * n);
    const texture = new THREE.DataTexture(this.data, ny * nz, nx, THREE.RGBAFormat, THREE.FloatType);
    texture.minFilter = THREE.NearestFilter;
    texture.magFilter = THREE.NearestFilter;
    texture.generateMipmaps = false;
    texture.flipY = false;
    texture.unpackAlignment = 4;
    texture.name = 'latticework:displacements';
    // ranges are only honoured once the texture exists on the GPU: its first upload is a whole one
    texture.onUpdate = () => { this.uploaded = true; };
    this.texture = texture;
  }

  /** Width × height of the texture: (ny·nz) × nx. */
  get size(): [number, number] {
    return [this.counts[1] * this.counts[2], this.counts[0]];
  }

  /** Writes every point and asks for a whole upload. */
  setAll(lattice: Lattice): void {
    this.check(lattice);
    lattice.displacements(this.current);
    const cur = this.current, d = this.data;
    for (let q = 0; q < cur.length / 3; q++) this.write(q, cur, d);
    this.applied.set(cur);
    this.texture.clearUpdateRanges();
    this.texture.needsUpdate = true;
    this.filled = true;
    this.updateBounds();
  }

  /** Finds the points that changed since the last call and sends only them; returns how many changed. */
  sync(lattice: Lattice): number {
    this.check(lattice);
    if (!this.filled) { this.setAll(lattice); return lattice.count; }
    lattice.displacements(this.current);
    const cur = this.current, old = this.applied;
    let changed = 0;
    const ranges = this.uploaded;
    const limit = Math.max(1, PARTIAL_LIMIT * lattice.count);
    for (let q = 0; q < lattice.count; q++) {
      const q3 = 3 * q;
      if (cur[q3] === old[q3] && cur[q3 + 1] === old[q3 + 1] && cur[q3 + 2] === old[q3 + 2]) continue;
      this.write(q, cur, this.data);
      old[q3] = cur[q3]; old[q3 + 1] = cur[q3 + 1]; old[q3 + 2] = cur[q3 + 2];
      if (ranges && changed < limit) this.texture.addUpdateRange(4 * q, 4);
      changed++;
    }
    if (changed > 0) {
      if (!ranges || changed >= limit) this.texture.clearUpdateRanges();
      this.texture.needsUpdate = true;
      this.updateBounds();
    }
    return changed;
  }

  /** Sends the listed points (the caller knows what moved). */
  update(lattice: Lattice, changed: ArrayLike<number>): void {
    this.check(lattice);
    if (!this.filled) { this.setAll(lattice); return; }
    lattice.displacements(this.current);
    const partial = this.uploaded && changed.length < Math.max(1, PARTIAL_LIMIT * lattice.count);
    for (let e = 0; e < changed.length; e++) {
      const q = changed[e];
      if (!Number.isInteger(q) || q < 0 || q >= lattice.count) throw new FfdError(`changed: control point index ${q} is out of range`);
      this.write(q, this.current, this.data);
      this.applied[3 * q] = this.current[3 * q]; this.applied[3 * q + 1] = this.current[3 * q + 1]; this.applied[3 * q + 2] = this.current[3 * q + 2];
      if (partial) this.texture.addUpdateRange(4 * q, 4);
    }
    if (!partial) this.texture.clearUpdateRanges();
    this.texture.needsUpdate = true;
    this.updateBounds();
  }

  /** Texture data as uploaded (RGBA per point; for tests and the agreement harness). */
  get texels(): Float32Array {
    return this.data;
  }

  dispose(): void {
    this.texture.dispose();
  }

  private write(q: number, cur: Float64Array, d: Float32Array): void {
    d[4 * q] = cur[3 * q]; d[4 * q + 1] = cur[3 * q + 1]; d[4 * q + 2] = cur[3 * q + 2]; d[4 * q + 3] = 0;
  }

  private updateBounds(): void {
    const a = this.applied, min = this.min, max = this.max;
    min.fill(Infinity); max.fill(-Infinity);
    for (let q = 0; q < a.length; q += 3) {
      for (let c = 0; c < 3; c++) {
        const v = a[q + c];
        if (v < min[c]) min[c] = v;
        if (v > max[c]) max[c] = v;
      }
    }
  }

  private check(lattice: Lattice): void {
    const [nx, ny, nz] = this.counts;
    if (lattice.counts[0] !== nx || lattice.counts[1] !== ny || lattice.counts[2] !== nz) {
      throw new FfdError(`lattice: counts ${lattice.counts.join('×')} do not match this texture's ${nx}×${ny}×${nz}; bind again`);
    }
  }
}
