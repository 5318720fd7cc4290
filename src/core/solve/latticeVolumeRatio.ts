import { AxisBasis } from '../basis.js';
import { dualRows } from '../frame.js';
import { requireBox } from '../shape/latticeShape.js';
import type { Lattice } from '../lattice.js';
import type { BasisKind } from '../types.js';
import { gaussLegendre } from './gaussLegendre.js';

/**
 * ∫ det J over the lattice box divided by the box volume: the deformed box's volume relative to the
 * rest box (1 for the rest lattice; < 1 where it is squeezed; folded regions count negatively).
 *
 * det J is a polynomial on each cell of the quadrature grid: per axis, degree ≤ 3·(n−1) for Bernstein
 * (global), ≤ 9 per cell for the cubic bases and ≤ 3 per cell for linear. A Gauss–Legendre rule
 * exact for that degree on each axis makes the result exact up to rounding. The field is evaluated
 * on the tensor grid of quadrature points by contracting one axis at a time (cost ~ g·N, not g³·N).
 */
export function latticeVolumeRatio(lattice: Lattice): number {
  requireBox(lattice.shape, 'volume ratio');
  const [nx, ny, nz] = lattice.counts;
  const X = axisRule(lattice.basis[0], nx), Y = axisRule(lattice.basis[1], ny), Z = axisRule(lattice.basis[2], nz);
  const gx = X.weights.length, gy = Y.weights.length, gz = Z.weights.length;
  const d = lattice.displacements();
  // Stage 1, along u: Z0 = Σ_k Wz·d, Z1 = Σ_k dWz·d, indexed [(i·ny + j)·gz + e]·3
  const Z0 = new Float64Array(nx * ny * gz * 3), Z1 = new Float64Array(nx * ny * gz * 3);
  for (let ij = 0; ij < nx * ny; ij++) {
    for (let e = 0; e < gz; e++) {
      let a0 = 0, a1 = 0, a2 = 0, b0 = 0, b1 = 0, b2 = 0;
      for (let k = 0; k < nz; k++) {
        const w = Z.w[e * nz + k], v = Z.dw[e * nz + k];
        if (w === 0 && v === 0) continue;
        const q = 3 * (ij * nz + k);
        a0 += w * d[q]; a1 += w * d[q + 1]; a2 += w * d[q + 2];
        b0 += v * d[q]; b1 += v * d[q + 1]; b2 += v * d[q + 2];
      }
      const o = 3 * (ij * gz + e);
      Z0[o] = a0; Z0[o + 1] = a1; Z0[o + 2] = a2; Z1[o] = b0; Z1[o + 1] = b1; Z1[o + 2] = b2;
    }
  }
  // Stage 2, along t: Y00 = Σ_j Wy·Z0, Y10 = Σ_j dWy·Z0, Y01 = Σ_j Wy·Z1, indexed [(i·gy + b)·gz + e]·3
  const size2 = nx * gy * gz * 3;
  const Y00 = new Float64Array(size2), Y10 = new Float64Array(size2), Y01 = new Float64Array(size2);
  for (let i = 0; i < nx; i++) for (let b = 0; b < gy; b++) for (let j = 0; j < ny; j++) {
    const w = Y.w[b * ny + j], v = Y.dw[b * ny + j];
    if (w === 0 && v === 0) continue;
    const src = 3 * (i * ny + j) * gz, dst = 3 * (i * gy + b) * gz;
    for (let e = 0; e < 3 * gz; e++) {
      Y00[dst + e] += w * Z0[src + e]; Y10[dst + e] += v * Z0[src + e]; Y01[dst + e] += w * Z1[src + e];
    }
  }
  // Stage 3, along s, and det J = det(I + [∂D/∂s ∂D/∂t ∂D/∂u]·dual) at each point
  const m = dualRows(lattice.frame), Ds = new Float64Array(3), Dt = new Float64Array(3), Du = new Float64Array(3);
  let total = 0;
  for (let a = 0; a < gx; a++) for (let b = 0; b < gy; b++) for (let e = 0; e < gz; e++) {
    Ds.fill(0); Dt.fill(0); Du.fill(0);
    for (let i = 0; i < nx; i++) {
      const w = X.w[a * nx + i], v = X.dw[a * nx + i];
      if (w === 0 && v === 0) continue;
      const o = 3 * ((i * gy + b) * gz + e);
      for (let r = 0; r < 3; r++) { Ds[r] += v * Y00[o + r]; Dt[r] += w * Y10[o + r]; Du[r] += w * Y01[o + r]; }
    }
    const J = (r: number, c: number): number => (r === c ? 1 : 0) + Ds[r] * m[c] + Dt[r] * m[3 + c] + Du[r] * m[6 + c];
    const det = J(0, 0) * (J(1, 1) * J(2, 2) - J(1, 2) * J(2, 1)) - J(0, 1) * (J(1, 0) * J(2, 2) - J(1, 2) * J(2, 0)) + J(0, 2) * (J(1, 0) * J(2, 1) - J(1, 1) * J(2, 0));
    total += X.weights[a] * Y.weights[b] * Z.weights[e] * det;
  }
  return total;
}

interface AxisRule { weights: Float64Array; w: Float64Array; dw: Float64Array }

/** Quadrature points of one axis and the dense basis rows (g × n) and their s-derivatives there. */
function axisRule(kind: BasisKind, n: number): AxisRule {
  let s: Float64Array, weights: Float64Array;
  if (kind === 'bernstein') {
    ({ nodes: s, weights } = gaussLegendre(Math.ceil((3 * (n - 1) + 1) / 2)));
  } else {
    const rule = gaussLegendre(kind === 'linear' ? 2 : 5), cells = n - 1, g = rule.nodes.length;
    s = new Float64Array(cells * g); weights = new Float64Array(cells * g);
    for (let c = 0; c < cells; c++) for (let p = 0; p < g; p++) {
      s[c * g + p] = (c + rule.nodes[p]) / cells; weights[c * g + p] = rule.weights[p] / cells;
    }
  }
  const basis = new AxisBasis(kind, n), g = s.length;
  const idx = new Int32Array(basis.m), wv = new Float64Array(basis.m), dv = new Float64Array(basis.m);
  const w = new Float64Array(g * n), dw = new Float64Array(g * n);
  for (let p = 0; p < g; p++) {
    basis.eval(s[p], idx, wv, dv);
    for (let e = 0; e < basis.m; e++) { w[p * n + idx[e]] += wv[e]; dw[p * n + idx[e]] += dv[e]; }
  }
  return { weights, w, dw };
}
