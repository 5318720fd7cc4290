import { FfdBinding } from '../binding.js';
import { FfdError } from '../errors.js';
import { FieldEvaluator } from '../fieldEvaluator.js';
import { shapeKey } from '../shapeKey.js';
import type { Lattice } from '../lattice.js';
import { ConstraintSystem } from './constraintSystem.js';
import { meshClosure } from './meshVolume.js';
import { cellRuns } from './cellRuns.js';
import { copyToMembers, sumOverMembers } from './tiedFreeSet.js';
import { unconstrainedSystem, type VolumeCorrection, type VolumeKeeperOptions } from './volumeKeeper.js';

/**
 * The plain reference of VolumeKeeper, kept as it was before the scatter moved to a wasm kernel and the
 * line search to one pass (benchmark/solve.bench.ts times the two side by side; test/core/solve/
 * volumeKeeperFast.test.ts checks the fast one against it). Not exported from the package.
 *
 * "Preserve volume" for one closed mesh bound to one lattice shape (Hirota et al. 1999, Hahmann et
 * al. 2012). `correct` moves the free control points along the minimum-norm direction that changes
 * the enclosed volume, ∂V/∂P = Σ_v ∂V/∂x_v · w(x_v), with every component that would move a
 * constrained point projected out (the drag and pin constraints of a DirectManipulation keep holding
 * exactly). Because the mesh's vertices are linear in P, V along that direction is a cubic in the
 * step length: it is solved for V = V₀ exactly, so one correction normally reaches rounding level.
 */
export class ReferenceVolumeKeeper {
  readonly vertexCount: number;
  /** The volume `correct` restores; set at construction from the lattice as it is then. */
  targetVolume: number;
  private readonly index: Uint32Array;
  private readonly rest: Float64Array;
  private readonly local: Float64Array;
  private readonly moves: Uint8Array;
  /** Moving vertices sorted by lattice cell, and where each cell's run starts (plus the end). */
  private readonly order: Int32Array;
  private readonly runs: Int32Array;
  /** Chunk scratch for the gradient scatter: products wx·wy (node-major) and wz·∂V/∂x. */
  private readonly wxy: Float64Array;
  private readonly wzg: Float64Array;
  private readonly field: FieldEvaluator;
  /** The full evaluations (vertices, and vertices moved by a direction) run through the fast bound kernels. */
  private readonly binding: FfdBinding;
  private readonly probe: Lattice;
  private readonly shape: string;
  private readonly tolerance: number;
  private readonly maxIterations: number;
  private readonly pos: Float64Array; private readonly grad: Float64Array; private readonly dir: Float64Array;
  private readonly disp: Float64Array; private readonly g: Float64Array; private readonly D: Float64Array;

  constructor(lattice: Lattice, restPositions: ArrayLike<number>, index: ArrayLike<number>, options: VolumeKeeperOptions = {}) {
    const open = meshClosure(restPositions, index);
    if (open > 0) throw new FfdError(`preserve volume: the mesh is open (${open} edge${open === 1 ? '' : 's'} not shared by exactly two triangles), so it encloses no volume`);
    this.tolerance = options.tolerance ?? 1e-9;
    this.maxIterations = options.maxIterations ?? 4;
    const n = restPositions.length / 3;
    this.vertexCount = n;
    this.index = Uint32Array.from(index);
    this.rest = Float64Array.from(restPositions);
    this.field = new FieldEvaluator(lattice);
    this.shape = shapeKey(lattice);
    this.binding = FfdBinding.bind(lattice, this.rest);
    this.probe = lattice.clone();
    this.local = this.binding.localCoordinates;
    this.moves = new Uint8Array(n);
    for (let v = 0; v < n; v++) this.moves[v] = this.field.moves(this.local[3 * v], this.local[3 * v + 1], this.local[3 * v + 2]) ? 1 : 0;
    ({ order: this.order, runs: this.runs } = cellRuns(this.field, this.local, this.moves));
    const { bx, by, bz } = this.field;
    this.wxy = new Float64Array(bx.m * by.m * CHUNK);
    this.wzg = new Float64Array(3 * bz.m * CHUNK);
    this.pos = new Float64Array(3 * n); this.grad = new Float64Array(3 * n); this.dir = new Float64Array(3 * n);
    this.disp = new Float64Array(3 * lattice.count); this.g = new Float64Array(3 * lattice.count); this.D = new Float64Array(3 * lattice.count);
    this.targetVolume = this.volume(lattice);
    if (!(Math.abs(this.targetVolume) > 0)) throw new FfdError('preserve volume: the mesh encloses zero volume');
  }

  /** Enclosed volume of the mesh deformed by `lattice` (float64). */
  volume(lattice: Lattice): number {
    this.checkShape(lattice);
    this.deformInto(lattice);
    return this.volumeAndGradient(false);
  }

  /**
   * Restores `targetVolume` by moving free control points. `system` is a DirectManipulation's
   * `system` (its free set and its constraints, held exactly), or null for all points free, unconstrained.
   */
  correct(lattice: Lattice, system: ConstraintSystem | null = null): VolumeCorrection {
    this.checkShape(lattice);
    const sys = system ?? unconstrainedSystem(lattice);
    const free = sys.free, active = sys.active, V0 = this.targetVolume;
    const moved = new Uint8Array(lattice.count);
    let V = 0, iterations = 0;
    for (;;) {
      this.deformInto(lattice);
      V = this.volumeAndGradient(true);
      if (Math.abs(V - V0) <= this.tolerance * Math.abs(V0) || iterations >= this.maxIterations) break;
      this.scatterGradient();
      sumOverMembers(free, this.g);
      // y-space direction h = W^½ g over the free points, then the constraint projection
      const nf = free.indices.length, h = new Float64Array(3 * nf);
      for (let f = 0; f < nf; f++) {
        const q = free.indices[f], sw = free.sqrtWeight[f];
        h[3 * f] = sw * this.g[3 * q]; h[3 * f + 1] = sw * this.g[3 * q + 1]; h[3 * f + 2] = sw * this.g[3 * q + 2];
      }
      const ha = new Float64Array(3 * active.length);
      for (let a = 0; a < active.length; a++) for (let d = 0; d < 3; d++) ha[3 * a + d] = h[3 * active[a] + d];
      sys.projectOut(ha);
      for (let a = 0; a < active.length; a++) for (let d = 0; d < 3; d++) h[3 * active[a] + d] = ha[3 * a + d];
      const D = this.D;
      D.fill(0);
      let slope = 0;
      for (let f = 0; f < nf; f++) {
        const q = free.indices[f], sw = free.sqrtWeight[f];
        for (let d = 0; d < 3; d++) { D[3 * q + d] = sw * h[3 * f + d]; slope += h[3 * f + d] * h[3 * f + d]; }
      }
      if (!(slope > 1e-300)) break; // the constraints leave no direction that changes the volume
      copyToMembers(free, D);
      this.gatherDirection(lattice);
      const [mu, predicted] = this.stepLength(V0);
      if (!Number.isFinite(mu)) break;
      const next = Float64Array.from(lattice.points);
      for (let f = 0; f < nf; f++) {
        for (const q of free.members ? free.members[f] : [free.indices[f]]) {
          for (let d = 0; d < 3; d++) next[3 * q + d] += mu * D[3 * q + d];
          if (D[3 * q] !== 0 || D[3 * q + 1] !== 0 || D[3 * q + 2] !== 0) moved[q] = 1;
        }
      }
      lattice.setPoints(next);
      iterations++;
      // V along the direction is an exact cubic: when it says the target is met, believe it rather
      // than pay another full evaluation to measure what rounding alone separates
      if (Math.abs(predicted - V0) <= this.tolerance * Math.abs(V0)) { V = predicted; break; }
    }
    const changed: number[] = [];
    for (let q = 0; q < moved.length; q++) if (moved[q]) changed.push(q);
    return { volume: V, relativeError: Math.abs(V - V0) / Math.abs(V0), iterations, changed: Int32Array.from(changed) };
  }

  /** pos = deformed vertices. */
  private deformInto(lattice: Lattice): void {
    this.binding.evaluate(lattice, { positions: this.pos });
  }

  /** V of pos; with `gradient`, also grad = ∂V/∂x per vertex. */
  private volumeAndGradient(gradient: boolean): number {
    const p = this.pos, idx = this.index, G = this.grad;
    if (gradient) G.fill(0);
    let sum = 0;
    for (let t = 0; t < idx.length; t += 3) {
      const a = 3 * idx[t], b = 3 * idx[t + 1], c = 3 * idx[t + 2];
      const ax = p[a], ay = p[a + 1], az = p[a + 2], bx = p[b], by = p[b + 1], bz = p[b + 2], cx = p[c], cy = p[c + 1], cz = p[c + 2];
      const bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
      sum += ax * bcx + ay * bcy + az * bcz;
      if (gradient) {
        G[a] += bcx; G[a + 1] += bcy; G[a + 2] += bcz;
        G[b] += cy * az - cz * ay; G[b + 1] += cz * ax - cx * az; G[b + 2] += cx * ay - cy * ax;
        G[c] += ay * bz - az * by; G[c + 1] += az * bx - ax * bz; G[c + 2] += ax * by - ay * bx;
      }
    }
    if (gradient) for (let i = 0; i < G.length; i++) G[i] /= 6;
    return sum / 6;
  }

  /**
   * g_q = Σ_v w_q(x_v) · ∂V/∂x_v. Vertices of one lattice cell share their control points, so they are
   * taken a chunk at a time: their weights go to scratch, then each control point's sum is formed in
   * registers and added once (instead of 64 read-modify-writes of g per vertex).
   */
  private scatterGradient(): void {
    const f = this.field, g = this.g, G = this.grad, L = this.local, order = this.order, runs = this.runs;
    const wxy = this.wxy, wzg = this.wzg;
    g.fill(0);
    const { bx, by, bz, ix, iy, iz, wx, wy, wz, ny, nz } = f;
    const mx = bx.m, my = by.m, mz = bz.m;
    const rix = new Int32Array(mx), riy = new Int32Array(my), riz = new Int32Array(mz);
    for (let r = 0; r + 1 < runs.length; r++) {
      const first = order[runs[r]];
      bx.eval(L[3 * first], rix, wx, null); by.eval(L[3 * first + 1], riy, wy, null); bz.eval(L[3 * first + 2], riz, wz, null);
      for (let p0 = runs[r]; p0 < runs[r + 1]; p0 += CHUNK) {
        const count = Math.min(CHUNK, runs[r + 1] - p0);
        for (let p = 0; p < count; p++) {
          const v = order[p0 + p];
          bx.eval(L[3 * v], ix, wx, null); by.eval(L[3 * v + 1], iy, wy, null); bz.eval(L[3 * v + 2], iz, wz, null);
          for (let a = 0; a < mx; a++) for (let b = 0; b < my; b++) wxy[(a * my + b) * CHUNK + p] = wx[a] * wy[b];
          const gx = G[3 * v], gy = G[3 * v + 1], gz = G[3 * v + 2];
          for (let c = 0; c < mz; c++) {
            const o = 3 * c * CHUNK + p;
            wzg[o] = wz[c] * gx; wzg[o + CHUNK] = wz[c] * gy; wzg[o + 2 * CHUNK] = wz[c] * gz;
          }
        }
        for (let a = 0; a < mx; a++) for (let b = 0; b < my; b++) {
          const o = (a * my + b) * CHUNK, rowB = (rix[a] * ny + riy[b]) * nz;
          for (let c = 0; c < mz; c++) {
            const oc = 3 * c * CHUNK;
            let sx = 0, sy = 0, sz = 0;
            for (let p = 0; p < count; p++) {
              const w = wxy[o + p];
              sx += w * wzg[oc + p]; sy += w * wzg[oc + CHUNK + p]; sz += w * wzg[oc + 2 * CHUNK + p];
            }
            const q = 3 * (rowB + riz[c]);
            g[q] += sx; g[q + 1] += sy; g[q + 2] += sz;
          }
        }
      }
    }
  }

  /** dir_v = Σ_q w_q(x_v) · D_q: how each vertex moves per unit step (the field of a probe lattice P⁰ + D). */
  private gatherDirection(lattice: Lattice): void {
    const d = lattice.displacements(this.disp), p = lattice.points, D = this.D, probe = this.probe;
    for (let i = 0; i < d.length; i++) d[i] = p[i] - d[i] + D[i];
    probe.setPoints(d);
    const e = this.dir, r = this.rest;
    this.binding.evaluate(probe, { positions: e });
    for (let i = 0; i < e.length; i++) e[i] -= r[i];
  }

  /** The root nearest 0 of V(pos + μ·dir) = V0, V being an exact cubic in μ; and V there. */
  private stepLength(V0: number): [number, number] {
    const p = this.pos, e = this.dir, idx = this.index;
    let k0 = 0, k1 = 0, k2 = 0, k3 = 0;
    for (let t = 0; t < idx.length; t += 3) {
      const a = 3 * idx[t], b = 3 * idx[t + 1], c = 3 * idx[t + 2];
      k0 += triple(p, a, p, b, p, c);
      k1 += triple(e, a, p, b, p, c) + triple(p, a, e, b, p, c) + triple(p, a, p, b, e, c);
      k2 += triple(e, a, e, b, p, c) + triple(e, a, p, b, e, c) + triple(p, a, e, b, e, c);
      k3 += triple(e, a, e, b, e, c);
    }
    const c0 = k0 / 6 - V0, c1 = k1 / 6, c2 = k2 / 6, c3 = k3 / 6;
    let mu = 0;
    for (let iter = 0; iter < 60; iter++) {
      const f = ((c3 * mu + c2) * mu + c1) * mu + c0, df = (3 * c3 * mu + 2 * c2) * mu + c1;
      if (df === 0) return [NaN, NaN];
      const step = f / df;
      mu -= step;
      if (Math.abs(step) <= 1e-15 * Math.abs(mu)) break;
    }
    return [mu, ((c3 * mu + c2) * mu + c1) * mu + c0 + V0];
  }

  private checkShape(lattice: Lattice): void {
    if (shapeKey(lattice) !== this.shape) throw new FfdError('preserve volume: the lattice frame, counts, basis or outside mode changed since the mesh was bound; make a new VolumeKeeper');
  }
}

/** Vertices per chunk of the gradient scatter. */
const CHUNK = 256;

function triple(u: Float64Array, i: number, v: Float64Array, j: number, w: Float64Array, k: number): number {
  return u[i] * (v[j + 1] * w[k + 2] - v[j + 2] * w[k + 1]) + u[i + 1] * (v[j + 2] * w[k] - v[j] * w[k + 2]) + u[i + 2] * (v[j] * w[k + 1] - v[j + 1] * w[k]);
}
