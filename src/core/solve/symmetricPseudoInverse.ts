import { jacobiEigen } from './jacobiEigen.js';

/** Pivots or eigenvalues below this fraction of the largest count as zero (a dependent constraint). */
export const RANK_TOLERANCE = 1e-11;
/** Above this size the O(n³·sweeps) Jacobi fallback is too slow; a tiny ridge is used instead. */
export const JACOBI_LIMIT = 300;
/** That ridge, relative to the largest diagonal entry. */
const FALLBACK_RIDGE = 1e-10;

/**
 * Applies (G + ridge·I)⁺ for a symmetric positive semi-definite n×n G. The fast path is a Cholesky
 * factorisation; if a pivot falls below RANK_TOLERANCE (dependent or duplicate constraints, more
 * constraints than free points) it falls back to a Jacobi eigen-decomposition and drops the null
 * directions, which is exactly the pseudo-inverse, so the caller gets the least-squares answer
 * (above JACOBI_LIMIT unknowns, a tiny ridge instead: see the constructor).
 */
export class SymmetricPseudoInverse {
  readonly n: number;
  /** Numerical rank of G + ridge·I. */
  readonly rank: number;
  private readonly chol: Float64Array | null;
  private readonly eigen: { values: Float64Array; vectors: Float64Array } | null;
  private readonly scratch: Float64Array;

  constructor(G: Float64Array, n: number, ridge = 0) {
    this.n = n;
    this.scratch = new Float64Array(n);
    const a = Float64Array.from(G);
    let maxDiag = 0;
    for (let i = 0; i < n; i++) { a[i * n + i] += ridge; maxDiag = Math.max(maxDiag, a[i * n + i]); }
    const L = cholesky(a, n, RANK_TOLERANCE * maxDiag);
    if (L) {
      this.chol = L; this.eigen = null; this.rank = n;
      return;
    }
    if (n > JACOBI_LIMIT) {
      // Large and rank-deficient: (G + εI)⁻¹. The caller multiplies by Aᵀ, which maps G's null
      // directions to zero, so Aᵀ(G + εI)⁻¹b is A⁺b up to O(ε): the Tikhonov limit, not the exact
      // pseudo-inverse. The rank is the number of pivots above the tolerance.
      const r = Float64Array.from(a);
      for (let i = 0; i < n; i++) r[i * n + i] += FALLBACK_RIDGE * maxDiag;
      const R = cholesky(r, n, 0);
      if (R) {
        let rank = 0;
        for (let i = 0; i < n; i++) if (R[i * n + i] * R[i * n + i] > 100 * FALLBACK_RIDGE * maxDiag) rank++;
        this.chol = R; this.eigen = null; this.rank = rank;
        return;
      }
    }
    const b = Float64Array.from(G);
    for (let i = 0; i < n; i++) b[i * n + i] += ridge;
    const e = jacobiEigen(b, n);
    let top = 0;
    for (let i = 0; i < n; i++) top = Math.max(top, e.values[i]);
    let rank = 0;
    for (let i = 0; i < n; i++) {
      if (e.values[i] > RANK_TOLERANCE * top) { e.values[i] = 1 / e.values[i]; rank++; } else e.values[i] = 0;
    }
    this.chol = null; this.eigen = e; this.rank = rank;
  }

  /** x ← (G + ridge·I)⁺ x for `cols` right-hand sides stored column-interleaved: x[r·cols + j]. */
  solveInPlace(x: Float64Array, cols: number): void {
    const n = this.n;
    if (this.chol) {
      const L = this.chol;
      for (let j = 0; j < cols; j++) {
        for (let r = 0; r < n; r++) { // L y = b
          let sum = x[r * cols + j];
          for (let c = 0; c < r; c++) sum -= L[r * n + c] * x[c * cols + j];
          x[r * cols + j] = sum / L[r * n + r];
        }
        for (let r = n - 1; r >= 0; r--) { // Lᵀ x = y
          let sum = x[r * cols + j];
          for (let c = r + 1; c < n; c++) sum -= L[c * n + r] * x[c * cols + j];
          x[r * cols + j] = sum / L[r * n + r];
        }
      }
      return;
    }
    const { values, vectors: V } = this.eigen!;
    const t = this.scratch;
    for (let j = 0; j < cols; j++) {
      for (let e = 0; e < n; e++) { // t = Λ⁺ Vᵀ x
        let sum = 0;
        for (let r = 0; r < n; r++) sum += V[r * n + e] * x[r * cols + j];
        t[e] = sum * values[e];
      }
      for (let r = 0; r < n; r++) {
        let sum = 0;
        for (let e = 0; e < n; e++) sum += V[r * n + e] * t[e];
        x[r * cols + j] = sum;
      }
    }
  }
}

/** Lower-triangular L with L·Lᵀ = a, or null when a pivot is ≤ `floor` (not safely positive definite). */
function cholesky(a: Float64Array, n: number, floor: number): Float64Array | null {
  const L = new Float64Array(n * n);
  for (let r = 0; r < n; r++) {
    for (let c = 0; c <= r; c++) {
      let sum = a[r * n + c];
      for (let k = 0; k < c; k++) sum -= L[r * n + k] * L[c * n + k];
      if (r === c) {
        if (!(sum > floor)) return null;
        L[r * n + r] = Math.sqrt(sum);
      } else {
        L[r * n + c] = sum / L[c * n + c];
      }
    }
  }
  return L;
}
