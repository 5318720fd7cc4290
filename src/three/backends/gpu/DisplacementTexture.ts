import * as THREE from 'three';
import { FfdError, Lattice, type Frame, type LatticeShape, type Vec3 } from '../../../core/index.js';

/** Above this share of changed control points one whole upload beats many row pieces. */
const PARTIAL_LIMIT = 0.25;

/**
 * The control-point displacements P − P⁰ of one lattice as an RGBA32F DataTexture (16 bytes a point; three.js
 * sub-uploads only RGBA). Texel (j·nz + k, i) holds point (i,j,k), so texel index = the lattice's flat index q
 * and a changed point is the range [4q, 4q+4) of the data: a drag step sends only those texels
 * (texture.addUpdateRange → texSubImage2D of one row piece; three.js merges neighbours in a row).
 * Displacements are P − P⁰ in float64 with the core's own rest grid (a rest Lattice's points, so the values
 * are lattice.displacements()' bits) and rounded once; a drag step costs one pass over the points, no allocation.
 * A cylinder or sphere holds lattice.displacements() itself: the points collapsed onto its axis, centre or
 * poles tied (each group's mean), so one moved point moves its whole group's texels.
 */
export class DisplacementTexture {
  readonly texture: THREE.DataTexture;
  readonly counts: Vec3;
  /** Component-wise bounds of the displacements uploaded last (for the bounding volumes). */
  readonly min = new Float64Array(3);
  readonly max = new Float64Array(3);
  private readonly data: Float32Array;
  /** The rest grid P⁰ of the bound frame (a box's). */
  private readonly restGrid: Float64Array;
  private readonly current: Float64Array;
  /** What the texture data holds, in float64, to find changes exactly as the core's sync does. */
  private readonly applied: Float64Array;
  private uploaded = false;
  private filled = false;
  /** A cylinder or sphere: displacements through lattice.displacements() (tied groups). */
  private readonly tied: boolean;

  constructor(frame: Frame, counts: Vec3, shape?: LatticeShape) {
    const [nx, ny, nz] = counts;
    this.tied = shape !== undefined && shape.kind !== 'box';
    // (a shaped one reads lattice.displacements(), which knows its own rest grid)
    this.restGrid = this.tied ? new Float64Array(0) : new Lattice({ frame, counts }).points;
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
    this.displacementsOf(lattice);
    const cur = this.current, d = this.data;
    for (let q = 0; q < cur.length / 3; q++) this.write(q, cur, d);
    this.applied.set(cur);
    this.texture.clearUpdateRanges();
    this.texture.needsUpdate = true;
    this.filled = true;
    this.updateBounds();
  }

  /**
   * Finds the points that changed since the last call and sends only them; returns how many changed.
   * One pass over the points: P − P⁰, the comparison with what the texture holds, and the bounds.
   */
  sync(lattice: Lattice): number {
    this.check(lattice);
    if (!this.filled) { this.setAll(lattice); return lattice.count; }
    const P = lattice.points, R = this.restGrid, old = this.applied, data = this.data, min = this.min, max = this.max;
    const tied = this.tied, cur = this.current;
    if (tied) lattice.displacements(cur);
    const ranges = this.uploaded;
    const limit = Math.max(1, PARTIAL_LIMIT * lattice.count);
    let changed = 0;
    let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
    for (let q = 0, q3 = 0; q < lattice.count; q++, q3 += 3) {
      const x = tied ? cur[q3]! : P[q3]! - R[q3]!, y = tied ? cur[q3 + 1]! : P[q3 + 1]! - R[q3 + 1]!, z = tied ? cur[q3 + 2]! : P[q3 + 2]! - R[q3 + 2]!;
      if (x < x0) x0 = x; if (x > x1) x1 = x;
      if (y < y0) y0 = y; if (y > y1) y1 = y;
      if (z < z0) z0 = z; if (z > z1) z1 = z;
      if (x === old[q3] && y === old[q3 + 1] && z === old[q3 + 2]) continue;
      old[q3] = x; old[q3 + 1] = y; old[q3 + 2] = z;
      const q4 = 4 * q;
      data[q4] = x; data[q4 + 1] = y; data[q4 + 2] = z;
      if (ranges && changed < limit) this.texture.addUpdateRange(q4, 4);
      changed++;
    }
    if (changed > 0) {
      if (!ranges || changed >= limit) this.texture.clearUpdateRanges();
      this.texture.needsUpdate = true;
      min[0] = x0; min[1] = y0; min[2] = z0; max[0] = x1; max[1] = y1; max[2] = z1;
    }
    return changed;
  }

  /**
   * Sends the listed points (the caller knows what moved): O(listed), not O(lattice), so a drag on a 64³
   * lattice stays cheap. The bounds only grow here (still bounds); sync() or setAll() make them tight again.
   * A cylinder or sphere: one pass (sync), since a listed point on the axis or a pole moves its group's mean.
   */
  update(lattice: Lattice, changed: ArrayLike<number>): void {
    this.check(lattice);
    if (!this.filled) { this.setAll(lattice); return; }
    if (this.tied) {
      for (let e = 0; e < changed.length; e++) {
        const q = changed[e]!;
        if (!Number.isInteger(q) || q < 0 || q >= lattice.count) throw new FfdError(`changed: control point index ${q} is out of range`);
      }
      this.sync(lattice);
      return;
    }
    const P = lattice.points, R = this.restGrid, old = this.applied, data = this.data, min = this.min, max = this.max;
    const partial = this.uploaded && changed.length < Math.max(1, PARTIAL_LIMIT * lattice.count);
    for (let e = 0; e < changed.length; e++) {
      const q = changed[e]!;
      if (!Number.isInteger(q) || q < 0 || q >= lattice.count) throw new FfdError(`changed: control point index ${q} is out of range`);
      for (let c = 0; c < 3; c++) {
        const v = P[3 * q + c]! - R[3 * q + c]!;
        old[3 * q + c] = v;
        data[4 * q + c] = v;
        if (v < min[c]!) min[c] = v;
        if (v > max[c]!) max[c] = v;
      }
      if (partial) this.texture.addUpdateRange(4 * q, 4);
    }
    if (!partial) this.texture.clearUpdateRanges();
    this.texture.needsUpdate = true;
  }

  /** Texture data as uploaded (RGBA per point; for tests and the agreement harness). */
  get texels(): Float32Array {
    return this.data;
  }

  dispose(): void {
    this.texture.dispose();
  }

  /** current = P − P⁰, as Lattice.displacements computes it. */
  private displacementsOf(lattice: Lattice): void {
    if (this.tied) { lattice.displacements(this.current); return; }
    const p = lattice.points, r = this.restGrid, out = this.current;
    for (let i = 0; i < out.length; i++) out[i] = p[i]! - r[i]!;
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
