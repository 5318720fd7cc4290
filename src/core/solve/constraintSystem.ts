import { FfdError } from '../errors.js';
import type { ConstraintRows } from './constraintRows.js';
import type { FreeSet } from './freeSet.js';
import { SymmetricPseudoInverse } from './symmetricPseudoInverse.js';

/**
 * The linear system of a direct-manipulation solve, scaled so that a plain minimum-norm
 * least-squares problem gives the answer: A = C^½ · B · W^½ (m × active free points), with C the
 * constraint weights and W the free points' weights. With y = W^-½ ΔP and b = C^½ ΔX,
 * y = A⁺ b is the least-squares solution of smallest norm (Hsu et al.'s ΔP = Bᵀ(BBᵀ)⁻¹ΔX when
 * the constraints are independent and fewer than the free points), one solve per coordinate.
 *
 * "Active" free points are those some constraint row touches; the others never move in the
 * solve, but the volume correction may move them (they are unconstrained).
 * Route: m ≤ active uses the m×m Gram A·Aᵀ (A⁺ = Aᵀ(AAᵀ)⁺), more constraints than active points the
 * normal matrix Aᵀ·A (A⁺ = (AᵀA)⁺Aᵀ). Damping λ adds λ·I to either: the Tikhonov solution
 * min ‖Ay − b‖² + λ‖y‖².
 */
export class ConstraintSystem {
  readonly rows: ConstraintRows;
  readonly free: FreeSet;
  readonly m: number;
  readonly damping: number;
  /** Positions in free.indices of the active points. */
  readonly active: Int32Array;
  /** A, m × active, row-major. */
  readonly A: Float64Array;
  readonly sqrtC: Float64Array;
  readonly route: 'gram' | 'normal';
  private readonly factor: SymmetricPseudoInverse;
  private exactFactor: SymmetricPseudoInverse | null;
  private readonly gram: Float64Array;
  private readonly zm: Float64Array;
  private readonly za: Float64Array;

  constructor(rows: ConstraintRows, free: FreeSet, weights: ArrayLike<number> | null, damping = 0) {
    if (!(damping >= 0) || !Number.isFinite(damping)) throw new FfdError(`damping must be a non-negative number, got ${String(damping)}`);
    const m = rows.m;
    this.rows = rows; this.free = free; this.m = m; this.damping = damping;
    this.sqrtC = new Float64Array(m);
    for (let c = 0; c < m; c++) {
      const w = weights ? weights[c] : 1;
      if (!(w > 0) || !Number.isFinite(w)) throw new FfdError(`constraint ${c}: weight must be a positive number, got ${String(w)}`);
      this.sqrtC[c] = Math.sqrt(w);
    }
    this.active = activePoints(rows, free);
    const n = this.active.length;
    this.A = new Float64Array(m * n);
    fillScaledRows(this.A, rows, free, this.active, this.sqrtC);
    this.route = m <= n ? 'gram' : 'normal';
    this.gram = this.route === 'gram' ? this.gramMatrix() : this.normalMatrix();
    this.factor = new SymmetricPseudoInverse(this.gram, this.route === 'gram' ? m : n, damping);
    this.exactFactor = damping === 0 ? this.factor : null;
    this.zm = new Float64Array(3 * m);
    this.za = new Float64Array(3 * n);
  }

  /** Numerical rank of the (damped) system. */
  get rank(): number {
    return this.factor.rank;
  }

  /**
   * ΔP for constraint displacements ΔX (3m, xyz per constraint): writes 3 numbers per active point
   * into `out` (3·active, in the order of `active`), the change of control point
   * free.indices[active[a]] (of each of free.members[active[a]] on a tied group).
   */
  solve(deltaX: ArrayLike<number>, out: Float64Array): void {
    const m = this.m, n = this.active.length, z = this.zm;
    for (let c = 0; c < m; c++) for (let d = 0; d < 3; d++) z[3 * c + d] = this.sqrtC[c] * deltaX[3 * c + d];
    this.pseudoSolve(this.factor, z, out);
    for (let a = 0; a < n; a++) {
      const sw = this.free.sqrtWeight[this.active[a]];
      out[3 * a] *= sw; out[3 * a + 1] *= sw; out[3 * a + 2] *= sw;
    }
  }

  /**
   * What the last `solve` achieves at each constraint, B·ΔP (3m), from the cached matrices: G·z on the
   * Gram route (O(m²)), A·y on the normal route.
   */
  achieved(deltaP: Float64Array, out: Float64Array): void {
    const m = this.m, n = this.active.length;
    if (this.route === 'gram') {
      const G = this.gram, z = this.zm;
      for (let c = 0; c < m; c++) {
        let x = 0, y = 0, w = 0;
        for (let b = 0; b < m; b++) { const g = G[c * m + b]; x += g * z[3 * b]; y += g * z[3 * b + 1]; w += g * z[3 * b + 2]; }
        const s = this.sqrtC[c];
        out[3 * c] = x / s; out[3 * c + 1] = y / s; out[3 * c + 2] = w / s;
      }
      return;
    }
    const A = this.A;
    for (let c = 0; c < m; c++) {
      let x = 0, y = 0, w = 0;
      for (let a = 0; a < n; a++) {
        const v = A[c * n + a] / this.free.sqrtWeight[this.active[a]];
        x += v * deltaP[3 * a]; y += v * deltaP[3 * a + 1]; w += v * deltaP[3 * a + 2];
      }
      const s = this.sqrtC[c];
      out[3 * c] = x / s; out[3 * c + 1] = y / s; out[3 * c + 2] = w / s;
    }
  }

  /**
   * h ← (I − A⁺A) h on the active entries (3 per active point, y-space): removes every component
   * that would move a constrained point, keeping the rest. Always undamped, so constraints hold exactly.
   */
  projectOut(h: Float64Array): void {
    const m = this.m, n = this.active.length, A = this.A, z = this.zm, y = this.za;
    if (m === 0 || n === 0) return;
    for (let c = 0; c < m; c++) {
      let x = 0, yv = 0, zv = 0;
      for (let a = 0; a < n; a++) { const w = A[c * n + a]; x += w * h[3 * a]; yv += w * h[3 * a + 1]; zv += w * h[3 * a + 2]; }
      z[3 * c] = x; z[3 * c + 1] = yv; z[3 * c + 2] = zv;
    }
    this.exactFactor ??= new SymmetricPseudoInverse(this.gram, this.route === 'gram' ? m : n, 0);
    this.pseudoSolve(this.exactFactor, z, y);
    for (let i = 0; i < 3 * n; i++) h[i] -= y[i];
  }

  /** y = A⁺ b through the chosen route; b is 3m (overwritten), y is 3·active. */
  private pseudoSolve(factor: SymmetricPseudoInverse, b: Float64Array, y: Float64Array): void {
    const m = this.m, n = this.active.length, A = this.A;
    if (this.route === 'gram') {
      factor.solveInPlace(b, 3);
      for (let a = 0; a < n; a++) {
        let x = 0, yv = 0, zv = 0;
        for (let c = 0; c < m; c++) { const w = A[c * n + a]; x += w * b[3 * c]; yv += w * b[3 * c + 1]; zv += w * b[3 * c + 2]; }
        y[3 * a] = x; y[3 * a + 1] = yv; y[3 * a + 2] = zv;
      }
    } else {
      y.fill(0, 0, 3 * n);
      for (let c = 0; c < m; c++) {
        const bx = b[3 * c], by = b[3 * c + 1], bz = b[3 * c + 2];
        for (let a = 0; a < n; a++) { const w = A[c * n + a]; y[3 * a] += w * bx; y[3 * a + 1] += w * by; y[3 * a + 2] += w * bz; }
      }
      factor.solveInPlace(y, 3);
    }
  }

  /** A·Aᵀ; for an index-box free set with unit weights the tensor rows make it a product of per-axis dots. */
  private gramMatrix(): Float64Array {
    const m = this.m, n = this.active.length, G = new Float64Array(m * m), rows = this.rows, box = this.free.box;
    if (box) {
      const [nx, ny, nz] = rows.counts;
      const axisDot = (w: Float64Array, size: number, a: number, b: number, lo: number, hi: number): number => {
        let sum = 0;
        for (let i = lo; i <= hi; i++) sum += w[a * size + i] * w[b * size + i];
        return sum;
      };
      for (let a = 0; a < m; a++) for (let b = 0; b <= a; b++) {
        const g = this.sqrtC[a] * this.sqrtC[b] * axisDot(rows.wx, nx, a, b, box[0], box[1]) * axisDot(rows.wy, ny, a, b, box[2], box[3]) * axisDot(rows.wz, nz, a, b, box[4], box[5]);
        G[a * m + b] = g; G[b * m + a] = g;
      }
      return G;
    }
    const A = this.A;
    for (let a = 0; a < m; a++) for (let b = 0; b <= a; b++) {
      let sum = 0;
      for (let k = 0; k < n; k++) sum += A[a * n + k] * A[b * n + k];
      G[a * m + b] = sum; G[b * m + a] = sum;
    }
    return G;
  }

  private normalMatrix(): Float64Array {
    const m = this.m, n = this.active.length, M = new Float64Array(n * n), A = this.A;
    for (let c = 0; c < m; c++) {
      for (let a = 0; a < n; a++) {
        const wa = A[c * n + a];
        if (wa === 0) continue;
        for (let b = 0; b <= a; b++) M[a * n + b] += wa * A[c * n + b];
      }
    }
    for (let a = 0; a < n; a++) for (let b = 0; b < a; b++) M[b * n + a] = M[a * n + b];
    return M;
  }
}

/** Positions in free.indices of the free points inside some constraint's support box. */
function activePoints(rows: ConstraintRows, free: FreeSet): Int32Array {
  const [nx, ny, nz] = rows.counts, s = rows.support, touched = new Uint8Array(nx * ny * nz);
  for (let c = 0; c < rows.m; c++) {
    const i0 = s[6 * c], i1 = s[6 * c + 1], j0 = s[6 * c + 2], j1 = s[6 * c + 3], k0 = s[6 * c + 4], k1 = s[6 * c + 5];
    for (let i = i0; i <= i1; i++) for (let j = j0; j <= j1; j++) {
      const row = (i * ny + j) * nz;
      touched.fill(1, row + k0, row + k1 + 1);
    }
  }
  const indices = free.indices, members = free.members, out = new Int32Array(indices.length);
  let n = 0;
  for (let f = 0; f < indices.length; f++) {
    if (members ? members[f].some((q) => touched[q]) : touched[indices[f]]) out[n++] = f;
  }
  return out.slice(0, n);
}

/** A[c][a] = √c_c · B_c(q_a) · √w_a, row by row so A is written in order. */
function fillScaledRows(A: Float64Array, rows: ConstraintRows, free: FreeSet, active: Int32Array, sqrtC: Float64Array): void {
  const [nx, ny, nz] = rows.counts, n = active.length, wx = rows.wx, wy = rows.wy, wz = rows.wz;
  const box = free.box;
  if (box && n === free.indices.length) {
    // every point of an index box with unit weights is active (Bernstein): fill the tensor products in order
    for (let c = 0; c < rows.m; c++) {
      const ox = c * nx, oy = c * ny, oz = c * nz, sc = sqrtC[c];
      let a = c * n;
      for (let i = box[0]; i <= box[1]; i++) {
        const xi = sc * wx[ox + i];
        for (let j = box[2]; j <= box[3]; j++) {
          const xij = xi * wy[oy + j];
          for (let k = box[4]; k <= box[5]; k++) A[a++] = xij * wz[oz + k];
        }
      }
    }
    return;
  }
  if (free.members) { fillTiedRows(A, rows, free, active, sqrtC); return; }
  const ai = new Int32Array(n), aj = new Int32Array(n), ak = new Int32Array(n), sw = new Float64Array(n);
  for (let a = 0; a < n; a++) {
    const f = active[a], q = free.indices[f];
    ai[a] = Math.floor(q / (ny * nz)); aj[a] = Math.floor(q / nz) % ny; ak[a] = q % nz; sw[a] = free.sqrtWeight[f];
  }
  for (let c = 0; c < rows.m; c++) {
    const ox = c * nx, oy = c * ny, oz = c * nz, row = c * n, sc = sqrtC[c];
    for (let a = 0; a < n; a++) A[row + a] = sc * wx[ox + ai[a]] * wy[oy + aj[a]] * wz[oz + ak[a]] * sw[a];
  }
}

/** fillScaledRows with tied groups (free.members): an unknown's column is the sum of its members' B. */
function fillTiedRows(A: Float64Array, rows: ConstraintRows, free: FreeSet, active: Int32Array, sqrtC: Float64Array): void {
  const [, ny, nz] = rows.counts, n = active.length, members = free.members!;
  for (let c = 0; c < rows.m; c++) {
    const row = c * n, sc = sqrtC[c];
    for (let a = 0; a < n; a++) {
      const f = active[a];
      let sum = 0;
      for (const q of members[f]) sum += rows.weight(c, Math.floor(q / (ny * nz)), Math.floor(q / nz) % ny, q % nz);
      A[row + a] = sc * sum * free.sqrtWeight[f];
    }
  }
}
