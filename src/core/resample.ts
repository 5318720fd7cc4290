import { AxisBasis } from './basis.js';
import { FfdError } from './errors.js';
import { Lattice, normalizeBases, validateCounts } from './lattice.js';
import { solveLeastSquares } from './leastSquares.js';
import { isPeriodic, shapeBases } from './shape/latticeShape.js';
import type { BasisKind, Vec3 } from './types.js';

/**
 * The linear map (nNew×nOld, row-major) taking one axis's displacement coefficients from the old
 * basis to the new. Bernstein→Bernstein refinement is exact degree elevation; everything else is a
 * least-squares fit of the new basis to the old curve sampled densely over [0,1].
 */
export function axisTransferMatrix(oldKind: BasisKind, nOld: number, newKind: BasisKind, nNew: number): Float64Array {
  if (oldKind === newKind && nOld === nNew) {
    const I = new Float64Array(nNew * nNew);
    for (let i = 0; i < nNew; i++) I[i * nNew + i] = 1;
    return I;
  }
  if (oldKind === 'bernstein' && newKind === 'bernstein' && nNew > nOld) return elevationMatrix(nOld, nNew);
  const samples = 4 * Math.max(nOld, nNew) + 1;
  const oldB = new AxisBasis(oldKind, nOld), newB = new AxisBasis(newKind, nNew);
  const A = new Float64Array(samples * nNew);
  const B = new Float64Array(samples * nOld);
  const idx = new Int32Array(Math.max(nOld, nNew, 4));
  const w = new Float64Array(Math.max(nOld, nNew, 4));
  for (let a = 0; a < samples; a++) {
    const s = a / (samples - 1);
    newB.eval(s, idx, w, null);
    for (let e = 0; e < newB.m; e++) A[a * nNew + idx[e]] += w[e];
    oldB.eval(s, idx, w, null);
    for (let e = 0; e < oldB.m; e++) B[a * nOld + idx[e]] += w[e];
  }
  return solveLeastSquares(A, samples, nNew, B, nOld);
}

/**
 * The same for a periodic B-spline axis (a full turn): a least-squares fit over one turn, exact
 * when the new spline space holds the old one (nNew a multiple of nOld: uniform refinement).
 */
export function periodicTransferMatrix(nOld: number, nNew: number): Float64Array {
  const samples = 8 * Math.max(nOld, nNew);
  const oldB = new AxisBasis('bspline', nOld, true), newB = new AxisBasis('bspline', nNew, true);
  const A = new Float64Array(samples * nNew), B = new Float64Array(samples * nOld);
  const idx = new Int32Array(4), w = new Float64Array(4);
  for (let a = 0; a < samples; a++) {
    const t = a / samples;
    newB.eval(t, idx, w, null);
    for (let e = 0; e < 4; e++) A[a * nNew + idx[e]] += w[e];
    oldB.eval(t, idx, w, null);
    for (let e = 0; e < 4; e++) B[a * nOld + idx[e]] += w[e];
  }
  return solveLeastSquares(A, samples, nNew, B, nOld);
}

/** Bernstein degree elevation from n to N points, as an N×n matrix (product of one-step elevations). */
function elevationMatrix(n: number, N: number): Float64Array {
  let M = new Float64Array(n * n);
  for (let i = 0; i < n; i++) M[i * n + i] = 1;
  for (let cur = n; cur < N; cur++) {
    // one step from cur points (degree d = cur−1) to cur+1: c'_i = (i/(d+1)) c_{i−1} + (1 − i/(d+1)) c_i
    const next = new Float64Array((cur + 1) * n);
    const d1 = cur;
    for (let i = 0; i <= cur; i++) {
      const a = i / d1;
      for (let c = 0; c < n; c++) {
        const prev = i > 0 ? M[(i - 1) * n + c] : 0;
        const same = i < cur ? M[i * n + c] : 0;
        next[i * n + c] = a * prev + (1 - a) * same;
      }
    }
    M = next;
  }
  return M;
}

/**
 * The same deformation on a lattice with other counts and/or bases (frame, shape and outside mode
 * kept). A cylinder's or sphere's axes resample in (s, t, u) as a box's do; a full turn's angular
 * axis stays the periodic B-spline (periodicTransferMatrix).
 */
export function resampleLattice(lattice: Lattice, counts: Vec3, basis?: BasisKind | readonly BasisKind[]): Lattice {
  const newCounts = validateCounts(counts);
  const given = basis ?? lattice.basis;
  const newBasis = shapeBases(lattice.shape, given, normalizeBases(given));
  const [ox, oy, oz] = lattice.counts;
  const [nx, ny, nz] = newCounts;
  const Mx = axisTransferMatrix(lattice.basis[0], ox, newBasis[0], nx);
  const My = isPeriodic(lattice.shape) ? (oy === ny ? axisTransferMatrix('bspline', oy, 'bspline', ny) : periodicTransferMatrix(oy, ny))
    : axisTransferMatrix(lattice.basis[1], oy, newBasis[1], ny);
  const Mz = axisTransferMatrix(lattice.basis[2], oz, newBasis[2], nz);
  const d = lattice.displacements();
  // contract axis by axis: (ox,oy,oz) → (nx,oy,oz) → (nx,ny,oz) → (nx,ny,nz), 3 components each
  const t1 = new Float64Array(3 * nx * oy * oz);
  for (let i = 0; i < nx; i++) for (let a = 0; a < ox; a++) {
    const w = Mx[i * ox + a];
    if (w === 0) continue;
    for (let jk = 0; jk < oy * oz; jk++) for (let c = 0; c < 3; c++) t1[3 * (i * oy * oz + jk) + c] += w * d[3 * (a * oy * oz + jk) + c];
  }
  const t2 = new Float64Array(3 * nx * ny * oz);
  for (let i = 0; i < nx; i++) for (let j = 0; j < ny; j++) for (let b = 0; b < oy; b++) {
    const w = My[j * oy + b];
    if (w === 0) continue;
    for (let k = 0; k < oz; k++) for (let c = 0; c < 3; c++) t2[3 * ((i * ny + j) * oz + k) + c] += w * t1[3 * ((i * oy + b) * oz + k) + c];
  }
  const out = new Lattice({ frame: lattice.frame, counts: newCounts, basis: newBasis, outside: lattice.outside, falloff: lattice.falloff, shape: lattice.shape });
  const pts = out.points;
  for (let ij = 0; ij < nx * ny; ij++) for (let k = 0; k < nz; k++) for (let cc = 0; cc < oz; cc++) {
    const w = Mz[k * oz + cc];
    if (w === 0) continue;
    for (let c = 0; c < 3; c++) pts[3 * (ij * nz + k) + c] += w * t2[3 * (ij * oz + cc) + c];
  }
  if (!pts.every(Number.isFinite)) throw new FfdError('resample: the fit produced non-finite control points');
  out.version++;
  return out;
}
