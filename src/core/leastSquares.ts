/**
 * Solves min ‖A·X − B‖ for X by Householder QR (stable where normal equations of high-degree
 * Bernstein matrices are not). A is m×n (m ≥ n, full column rank), B is m×r, both row-major;
 * returns X, n×r row-major.
 */
export function solveLeastSquares(A: Float64Array, m: number, n: number, B: Float64Array, r: number): Float64Array {
  const a = Float64Array.from(A);
  const b = Float64Array.from(B);
  for (let k = 0; k < n; k++) {
    let norm = 0;
    for (let i = k; i < m; i++) norm += a[i * n + k] * a[i * n + k];
    norm = Math.sqrt(norm);
    if (norm === 0) throw new Error('least squares: matrix is rank deficient');
    const alpha = a[k * n + k] > 0 ? -norm : norm;
    // v = x − alpha e1, stored in column k below the diagonal
    a[k * n + k] -= alpha;
    let vv = 0;
    for (let i = k; i < m; i++) vv += a[i * n + k] * a[i * n + k];
    if (vv > 0) {
      for (let j = k + 1; j < n; j++) {
        let dot = 0;
        for (let i = k; i < m; i++) dot += a[i * n + k] * a[i * n + j];
        const f = (2 * dot) / vv;
        for (let i = k; i < m; i++) a[i * n + j] -= f * a[i * n + k];
      }
      for (let j = 0; j < r; j++) {
        let dot = 0;
        for (let i = k; i < m; i++) dot += a[i * n + k] * b[i * r + j];
        const f = (2 * dot) / vv;
        for (let i = k; i < m; i++) b[i * r + j] -= f * a[i * n + k];
      }
    }
    a[k * n + k] = alpha;
  }
  // back substitution with R (upper triangle of a)
  const x = new Float64Array(n * r);
  for (let j = 0; j < r; j++) {
    for (let k = n - 1; k >= 0; k--) {
      let sum = b[k * r + j];
      for (let c = k + 1; c < n; c++) sum -= a[k * n + c] * x[c * r + j];
      x[k * r + j] = sum / a[k * n + k];
    }
  }
  return x;
}
