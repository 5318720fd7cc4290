import { FfdBinding } from '../binding.js';
import { weightScale, type BindWeights } from '../evaluate/pointScale.js';
import { FfdError } from '../errors.js';
import { FieldEvaluator } from '../fieldEvaluator.js';
import { shapeKey } from '../shapeKey.js';
import type { Lattice } from '../lattice.js';
import { ConstraintRows } from './constraintRows.js';
import { ConstraintSystem } from './constraintSystem.js';
import { meshClosure } from './meshVolume.js';
import { resolveFreeSet, type FreeSetSpec } from './freeSet.js';
import { cellRuns } from './cellRuns.js';
import { copyToMembers, sumOverMembers } from './tiedFreeSet.js';
import { createVolumeScatter } from '../wasm/kernels.js';
import type { VolumeScatter } from '../wasm/volumeLayout.js';

export interface VolumeKeeperOptions {
  /** Stop when |V − V₀| / |V₀| is at most this. Default 1e-9. */
  tolerance?: number;
  /** Corrections per call (each: gradient, projection, exact line search). Default 4. */
  maxIterations?: number;
  /** The weights × strength the mesh is deformed with (as FfdBinding.bind takes them). Default: none. */
  weights?: BindWeights;
}

export interface VolumeCorrection {
  /** Enclosed volume after the correction. */
  readonly volume: number;
  /** |V − V₀| / |V₀| after the correction. */
  readonly relativeError: number;
  /** Corrections applied (0: the volume was already within tolerance). */
  readonly iterations: number;
  /** Control points the correction moved, ascending (empty when none). */
  readonly changed: Int32Array;
}

/**
 * "Preserve volume" for one closed mesh bound to one lattice shape (Hirota et al. 1999, Hahmann et
 * al. 2012). `correct` moves the free control points along the minimum-norm direction that changes
 * the enclosed volume, ∂V/∂P = Σ_v ∂V/∂x_v · w(x_v), with every component that would move a
 * constrained point projected out (the drag and pin constraints of a DirectManipulation keep holding
 * exactly). Because the mesh's vertices are linear in P, V along that direction is a cubic in the
 * step length: it is solved for V = V₀ exactly, so one correction normally reaches rounding level.
 *
 * Cost of one correction (one iteration, the usual case): two full evaluations through the binding (the
 * mesh, and the field of the direction), a pass over the triangles for V and ∂V/∂x, the scatter onto
 * the control points (wasm, 192 multiply-adds a vertex for cubic bases, over basis weights cached here:
 * (mx + my + mz)·8 + 32 bytes a moving vertex, 128 MB at 1M) and a pass for the line search's cubic.
 * ReferenceVolumeKeeper (volumeKeeperReference.ts) is the plain code this replaced, kept to test against.
 */
export class VolumeKeeper {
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
  /**
   * The scatter's kernel (wasm, else its plain-JS twin) holding, in `order`, every moving vertex's basis
   * weights (computed once here, mx + my + mz per vertex) and, per correction, its ∂V/∂x; and per run
   * the control-point indices of its cell (ix…, iy…, iz…).
   */
  private readonly scatter: VolumeScatter;
  private readonly runNodes: Int32Array;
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
    this.binding = FfdBinding.bind(lattice, this.rest, undefined, options.weights);
    this.probe = lattice.clone();
    this.local = this.binding.localCoordinates;
    this.moves = new Uint8Array(n);
    // x_v = X_v + c_v·Σ w_q d_q: c_v (weights × strength × the falloff's φ) scales ∂x_v/∂P_q too
    const weighted = weightScale(n, options.weights), scale = new Float64Array(n), L = this.local;
    for (let v = 0; v < n; v++) {
      const c = (weighted ? weighted[v] : 1) * this.field.scaleAt(L[3 * v], L[3 * v + 1], L[3 * v + 2], null, 0);
      scale[v] = c;
      this.moves[v] = c > 0 && this.field.moves(L[3 * v], L[3 * v + 1], L[3 * v + 2]) ? 1 : 0;
    }
    ({ order: this.order, runs: this.runs } = cellRuns(this.field, this.local, this.moves));
    ({ scatter: this.scatter, runNodes: this.runNodes } = bindWeights(this.field, this.local, scale, this.order, this.runs));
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
      const [mu, predicted] = this.stepLength(V, V0);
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
   * g_q = Σ_v w_q(x_v) · ∂V/∂x_v, a cell (run) at a time: the kernel sums (wx_a·wy_b)·wz_c·∂V/∂x over the
   * run's vertices into one accumulator per node of the cell, which is then added to g once.
   * Bound at 1M vertices, 4×4×4 nodes a vertex: 64 · 3 multiply-adds (+ 80 multiplies for the weight
   * products) per vertex, 96 + 32 bytes read per vertex (weights, ∂V/∂x): ~128 MB and ~0.46 G flops.
   */
  private scatterGradient(): void {
    const f = this.field, g = this.g, G = this.grad, order = this.order, runs = this.runs, k = this.scatter;
    const mx = f.bx.m, my = f.by.m, mz = f.bz.m, s = mx + my + mz, { ny, nz } = f;
    const grad = k.grad, acc = k.acc, nodes = this.runNodes;
    for (let p = 0; p < order.length; p++) {
      const v = 3 * order[p];
      grad[4 * p] = G[v]; grad[4 * p + 1] = G[v + 1]; grad[4 * p + 2] = G[v + 2];
    }
    g.fill(0);
    for (let r = 0; r + 1 < runs.length; r++) {
      acc.fill(0);
      k.scatterRun(runs[r], runs[r + 1] - runs[r], mx, my, mz);
      const o = r * s;
      let n = 0;
      for (let a = 0; a < mx; a++) for (let b = 0; b < my; b++) {
        const rowB = (nodes[o + a] * ny + nodes[o + mx + b]) * nz;
        for (let c = 0; c < mz; c++, n += 4) {
          const q = 3 * (rowB + nodes[o + mx + my + c]);
          g[q] += acc[n]; g[q + 1] += acc[n + 1]; g[q + 2] += acc[n + 2];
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

  /**
   * The root nearest 0 of V(pos + μ·dir) = V0, V being an exact cubic in μ; and V there. V is the
   * volume at μ = 0 and grad its gradient (from volumeAndGradient), so the linear coefficient is
   * Σ_v grad_v·dir_v; one pass over the triangles gives the other two (3 cross, 3 dot products each).
   */
  private stepLength(V: number, V0: number): [number, number] {
    const p = this.pos, e = this.dir, idx = this.index, G = this.grad;
    let c1 = 0, k2 = 0, k3 = 0;
    for (let i = 0; i < G.length; i++) c1 += G[i] * e[i];
    for (let t = 0; t < idx.length; t += 3) {
      const a = 3 * idx[t], b = 3 * idx[t + 1], c = 3 * idx[t + 2];
      const eax = e[a], eay = e[a + 1], eaz = e[a + 2], ebx = e[b], eby = e[b + 1], ebz = e[b + 2], ecx = e[c], ecy = e[c + 1], ecz = e[c + 2];
      const bx = p[b], by = p[b + 1], bz = p[b + 2], cx = p[c], cy = p[c + 1], cz = p[c + 2];
      // eb×ec, and eb×c + b×ec
      const ux = eby * ecz - ebz * ecy, uy = ebz * ecx - ebx * ecz, uz = ebx * ecy - eby * ecx;
      const wx = eby * cz - ebz * cy + (by * ecz - bz * ecy), wy = ebz * cx - ebx * cz + (bz * ecx - bx * ecz), wz = ebx * cy - eby * cx + (bx * ecy - by * ecx);
      k3 += eax * ux + eay * uy + eaz * uz;
      k2 += p[a] * ux + p[a + 1] * uy + p[a + 2] * uz + (eax * wx + eay * wy + eaz * wz);
    }
    const c0 = V - V0, c2 = k2 / 6, c3 = k3 / 6;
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

/** A system with no constraints over `free` (default all control points): for corrections outside a drag. */
export function unconstrainedSystem(lattice: Lattice, free: FreeSetSpec = { kind: 'all' }): ConstraintSystem {
  const empty = new Float64Array(0);
  return new ConstraintSystem(new ConstraintRows(lattice, empty), resolveFreeSet(lattice, free, { local: empty, world: empty }), null, 0);
}

/**
 * The scatter's kernel filled with the moving vertices' basis weights, in `order` (the x axis's times the
 * vertex's scale c_v, so the products are c_v·wx·wy·wz = ∂x_v/∂P), and the control-point indices of each
 * run's cell (those of its first vertex: the run shares them).
 */
function bindWeights(field: FieldEvaluator, local: Float64Array, scale: Float64Array, order: Int32Array, runs: Int32Array): { scatter: VolumeScatter; runNodes: Int32Array } {
  const { bx, by, bz, ix, iy, iz, wx, wy, wz } = field;
  const mx = bx.m, my = by.m, mz = bz.m, s = mx + my + mz;
  const scatter = createVolumeScatter().reserve(order.length, s, mx * my * mz);
  const W = scatter.weights;
  for (let p = 0; p < order.length; p++) {
    const v = order[p], o = p * s;
    bx.eval(local[3 * v], ix, wx, null); by.eval(local[3 * v + 1], iy, wy, null); bz.eval(local[3 * v + 2], iz, wz, null);
    const c = scale[v];
    for (let a = 0; a < mx; a++) W[o + a] = c * wx[a]; // 1·w is w, bit for bit
    for (let b = 0; b < my; b++) W[o + mx + b] = wy[b];
    for (let c = 0; c < mz; c++) W[o + mx + my + c] = wz[c];
  }
  const runNodes = new Int32Array(Math.max(0, runs.length - 1) * s);
  for (let r = 0; r + 1 < runs.length; r++) {
    const v = order[runs[r]], o = r * s;
    bx.eval(local[3 * v], ix, wx, null); by.eval(local[3 * v + 1], iy, wy, null); bz.eval(local[3 * v + 2], iz, wz, null);
    for (let a = 0; a < mx; a++) runNodes[o + a] = ix[a];
    for (let b = 0; b < my; b++) runNodes[o + mx + b] = iy[b];
    for (let c = 0; c < mz; c++) runNodes[o + mx + my + c] = iz[c];
  }
  return { scatter, runNodes };
}
