import { bernsteinWeightsReference, binomialInto, cubicWeightsReference } from './kernelWeights.js';
import { strideFor, type CubicKind, type TensorContractor } from './tensorLayout.js';

/**
 * Plain-JS twin of the WebAssembly tensor kernels (tensorKernels.wat): the same contractions
 * (f64, and f32 with Math.fround after every operation) over the same memory layouts, written
 * for reading. It is the reference the tests compare the
 * wasm against and the fallback where WebAssembly SIMD is unavailable. Layouts: see
 * tensorLayout.ts. Per point the sums are taken in the same order as the wasm kernel
 * (c innermost, then b, then a), so in practice the two agree to the last bit.
 */

/**
 * The plain form of `finish`: dst[3·index[from+e] + comp] = rest[comp·restStride + from + e] +
 * out[comp·outStride + e] for e in 0..P−1 (rounded to float32 when dst is a Float32Array).
 */
function finishReference(P: number, from: number, rest: Float64Array, restStride: number,
  out: Float32Array | Float64Array, outStride: number, index: Int32Array, dst: Float32Array | Float64Array): void {
  for (let e = 0; e < P; e++) {
    const r = from + e, i = index[r];
    if (!(i >= 0 && 3 * i + 2 < dst.length)) throw new RangeError(`finish: target index ${i} out of range`);
    dst[3 * i] = rest[r] + out[e];
    dst[3 * i + 1] = rest[restStride + r] + out[outStride + e];
    dst[3 * i + 2] = rest[2 * restStride + r] + out[2 * outStride + e];
  }
}

/**
 * out[comp*stride + p] = Σ_a wx[a] Σ_b wy[b] Σ_c wz[c] block[((a*my + b)*mz + c)*3 + comp]
 * for p in 0..P-1, comp in 0..2.
 */
export function contractReference(
  P: number, mx: number, my: number, mz: number, stride: number,
  wx: Float64Array, wy: Float64Array, wz: Float64Array,
  block: Float64Array, out: Float64Array,
): void {
  for (let p = 0; p < P; p++) {
    let Dx = 0, Dy = 0, Dz = 0;
    let q = 0; // walks the block in storage order
    for (let a = 0; a < mx; a++) {
      let fx = 0, fy = 0, fz = 0;
      for (let b = 0; b < my; b++) {
        let ex = 0, ey = 0, ez = 0;
        for (let c = 0; c < mz; c++, q += 3) {
          const w = wz[c * stride + p];
          ex += w * block[q]; ey += w * block[q + 1]; ez += w * block[q + 2];
        }
        const w = wy[b * stride + p];
        fx += w * ex; fy += w * ey; fz += w * ez;
      }
      const w = wx[a * stride + p];
      Dx += w * fx; Dy += w * fy; Dz += w * fz;
    }
    out[p] = Dx; out[stride + p] = Dy; out[2 * stride + p] = Dz;
  }
}

/**
 * contractReference in float32 arithmetic: every product and every sum rounded to float32 (as the
 * wasm f32x4 kernel, which has no FMA), so the two agree to the bit.
 */
export function contract32Reference(
  P: number, mx: number, my: number, mz: number, stride: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array,
  block: Float32Array, out: Float32Array,
): void {
  const r = Math.fround;
  for (let p = 0; p < P; p++) {
    let Dx = 0, Dy = 0, Dz = 0;
    let q = 0;
    for (let a = 0; a < mx; a++) {
      let fx = 0, fy = 0, fz = 0;
      for (let b = 0; b < my; b++) {
        let ex = 0, ey = 0, ez = 0;
        for (let c = 0; c < mz; c++, q += 3) {
          const w = wz[c * stride + p];
          ex = r(ex + r(w * block[q])); ey = r(ey + r(w * block[q + 1])); ez = r(ez + r(w * block[q + 2]));
        }
        const w = wy[b * stride + p];
        fx = r(fx + r(w * ex)); fy = r(fy + r(w * ey)); fz = r(fz + r(w * ez));
      }
      const w = wx[a * stride + p];
      Dx = r(Dx + r(w * fx)); Dy = r(Dy + r(w * fy)); Dz = r(Dz + r(w * fz));
    }
    out[p] = Dx; out[stride + p] = Dy; out[2 * stride + p] = Dz;
  }
}

/** contractWithDerivativesReference in float32 arithmetic (every product and sum rounded), as the wasm f32x4 kernel. */
export function contractWithDerivatives32Reference(
  P: number, mx: number, my: number, mz: number, stride: number,
  wx: Float32Array, wy: Float32Array, wz: Float32Array,
  dx: Float32Array, dy: Float32Array, dz: Float32Array,
  block: Float32Array, out: Float32Array,
): void {
  const r = Math.fround;
  for (let p = 0; p < P; p++) {
    let Dx = 0, Dy = 0, Dz = 0, Sx = 0, Sy = 0, Sz = 0, Tx = 0, Ty = 0, Tz = 0, Ux = 0, Uy = 0, Uz = 0;
    let q = 0;
    for (let a = 0; a < mx; a++) {
      let fx = 0, fy = 0, fz = 0, gx = 0, gy = 0, gz = 0, hx = 0, hy = 0, hz = 0;
      for (let b = 0; b < my; b++) {
        let ex = 0, ey = 0, ez = 0, px = 0, py = 0, pz = 0;
        for (let c = 0; c < mz; c++, q += 3) {
          const w = wz[c * stride + p], dw = dz[c * stride + p];
          const d0 = block[q], d1 = block[q + 1], d2 = block[q + 2];
          ex = r(ex + r(w * d0)); px = r(px + r(dw * d0));
          ey = r(ey + r(w * d1)); py = r(py + r(dw * d1));
          ez = r(ez + r(w * d2)); pz = r(pz + r(dw * d2));
        }
        const w = wy[b * stride + p], dw = dy[b * stride + p];
        fx = r(fx + r(w * ex)); fy = r(fy + r(w * ey)); fz = r(fz + r(w * ez));
        gx = r(gx + r(dw * ex)); gy = r(gy + r(dw * ey)); gz = r(gz + r(dw * ez));
        hx = r(hx + r(w * px)); hy = r(hy + r(w * py)); hz = r(hz + r(w * pz));
      }
      const w = wx[a * stride + p], dw = dx[a * stride + p];
      Dx = r(Dx + r(w * fx)); Dy = r(Dy + r(w * fy)); Dz = r(Dz + r(w * fz));
      Sx = r(Sx + r(dw * fx)); Sy = r(Sy + r(dw * fy)); Sz = r(Sz + r(dw * fz));
      Tx = r(Tx + r(w * gx)); Ty = r(Ty + r(w * gy)); Tz = r(Tz + r(w * gz));
      Ux = r(Ux + r(w * hx)); Uy = r(Uy + r(w * hy)); Uz = r(Uz + r(w * hz));
    }
    out[p] = Dx; out[stride + p] = Dy; out[2 * stride + p] = Dz;
    out[3 * stride + p] = Sx; out[4 * stride + p] = Sy; out[5 * stride + p] = Sz;
    out[6 * stride + p] = Tx; out[7 * stride + p] = Ty; out[8 * stride + p] = Tz;
    out[9 * stride + p] = Ux; out[10 * stride + p] = Uy; out[11 * stride + p] = Uz;
  }
}

/**
 * As contractReference, plus the three local derivatives: out rows 0..11 are
 * [D (3), ∂D/∂s (3), ∂D/∂t (3), ∂D/∂u (3)], where ∂D/∂s uses dx in place of wx, ∂D/∂t dy in
 * place of wy and ∂D/∂u dz in place of wz.
 */
export function contractWithDerivativesReference(
  P: number, mx: number, my: number, mz: number, stride: number,
  wx: Float64Array, wy: Float64Array, wz: Float64Array,
  dx: Float64Array, dy: Float64Array, dz: Float64Array,
  block: Float64Array, out: Float64Array,
): void {
  for (let p = 0; p < P; p++) {
    let Dx = 0, Dy = 0, Dz = 0; // D
    let Sx = 0, Sy = 0, Sz = 0; // ∂D/∂s
    let Tx = 0, Ty = 0, Tz = 0; // ∂D/∂t
    let Ux = 0, Uy = 0, Uz = 0; // ∂D/∂u
    let q = 0;
    for (let a = 0; a < mx; a++) {
      let fx = 0, fy = 0, fz = 0; // Σ_b wy·e
      let gx = 0, gy = 0, gz = 0; // Σ_b dy·e
      let hx = 0, hy = 0, hz = 0; // Σ_b wy·e'
      for (let b = 0; b < my; b++) {
        let ex = 0, ey = 0, ez = 0; // Σ_c wz·d
        let px = 0, py = 0, pz = 0; // Σ_c dz·d  (e')
        for (let c = 0; c < mz; c++, q += 3) {
          const w = wz[c * stride + p], dw = dz[c * stride + p];
          const d0 = block[q], d1 = block[q + 1], d2 = block[q + 2];
          ex += w * d0; px += dw * d0;
          ey += w * d1; py += dw * d1;
          ez += w * d2; pz += dw * d2;
        }
        const w = wy[b * stride + p], dw = dy[b * stride + p];
        fx += w * ex; fy += w * ey; fz += w * ez;
        gx += dw * ex; gy += dw * ey; gz += dw * ez;
        hx += w * px; hy += w * py; hz += w * pz;
      }
      const w = wx[a * stride + p], dw = dx[a * stride + p];
      Dx += w * fx; Dy += w * fy; Dz += w * fz;
      Sx += dw * fx; Sy += dw * fy; Sz += dw * fz;
      Tx += w * gx; Ty += w * gy; Tz += w * gz;
      Ux += w * hx; Uy += w * hy; Uz += w * hz;
    }
    out[p] = Dx; out[stride + p] = Dy; out[2 * stride + p] = Dz;
    out[3 * stride + p] = Sx; out[4 * stride + p] = Sy; out[5 * stride + p] = Sz;
    out[6 * stride + p] = Tx; out[7 * stride + p] = Ty; out[8 * stride + p] = Tz;
    out[9 * stride + p] = Ux; out[10 * stride + p] = Uy; out[11 * stride + p] = Uz;
  }
}

const EMPTY = new Float64Array(0);
const EMPTY_I32 = new Int32Array(0);
const EMPTY_F32 = new Float32Array(0);

/**
 * The fallback: the TensorContractor API over ordinary Float64Arrays, running the reference
 * functions. Storage grows like the wasm memory does (capacities only ever increase).
 */
export class ReferenceTensorKernels implements TensorContractor {
  stride = 0;
  wx = EMPTY; wy = EMPTY; wz = EMPTY;
  dx = EMPTY; dy = EMPTY; dz = EMPTY;
  block = EMPTY;
  out = EMPTY;
  wx32 = EMPTY_F32; wy32 = EMPTY_F32; wz32 = EMPTY_F32;
  dx32 = EMPTY_F32; dy32 = EMPTY_F32; dz32 = EMPTY_F32;
  block32 = EMPTY_F32;
  out32 = EMPTY_F32;
  pointStride = 0;
  pointCoords = EMPTY; pointRest = EMPTY;
  pointIndex = EMPTY_I32;
  positions32 = EMPTY_F32;
  rows32 = EMPTY_F32;
  pointMap = EMPTY_I32;
  private cx = 0; private cy = 0; private cz = 0; private cd = false;
  /** Scratch of bernsteinWeightsFrom32: C(n−1, ·) and the powers of 1 − s. */
  private binom = new Float64Array(0);
  private rPow = new Float64Array(0);
  private binomDegree = -1;
  private disposed = false;

  reserve(points: number, mx: number, my: number, mz: number, derivatives: boolean): this {
    if (this.disposed) throw new RangeError('ReferenceTensorKernels: used after dispose()');
    const need = strideFor(points);
    if (need <= this.stride && mx <= this.cx && my <= this.cy && mz <= this.cz
      && (!derivatives || this.cd)) return this;
    const stride = this.stride = Math.max(need, this.stride);
    const cx = this.cx = Math.max(mx, this.cx);
    const cy = this.cy = Math.max(my, this.cy);
    const cz = this.cz = Math.max(mz, this.cz);
    const cd = this.cd = derivatives || this.cd;
    this.wx = new Float64Array(cx * stride);
    this.wy = new Float64Array(cy * stride);
    this.wz = new Float64Array(cz * stride);
    this.dx = cd ? new Float64Array(cx * stride) : EMPTY;
    this.dy = cd ? new Float64Array(cy * stride) : EMPTY;
    this.dz = cd ? new Float64Array(cz * stride) : EMPTY;
    this.block = new Float64Array(cx * cy * cz * 3);
    this.out = new Float64Array((cd ? 12 : 3) * stride);
    this.wx32 = new Float32Array(cx * stride);
    this.wy32 = new Float32Array(cy * stride);
    this.wz32 = new Float32Array(cz * stride);
    this.block32 = new Float32Array(cx * cy * cz * 3);
    this.dx32 = cd ? new Float32Array(cx * stride) : EMPTY_F32;
    this.dy32 = cd ? new Float32Array(cy * stride) : EMPTY_F32;
    this.dz32 = cd ? new Float32Array(cz * stride) : EMPTY_F32;
    this.out32 = new Float32Array((cd ? 12 : 3) * stride);
    return this;
  }

  reservePoints(points: number, targets: number): this {
    if (this.disposed) throw new RangeError('ReferenceTensorKernels: used after dispose()');
    const need = strideFor(points + 1);
    if (need <= this.pointStride && 3 * targets <= this.positions32.length) return this;
    const ps = this.pointStride = Math.max(need, this.pointStride);
    this.pointCoords = new Float64Array(3 * ps);
    this.pointRest = new Float64Array(3 * ps);
    this.pointIndex = new Int32Array(ps);
    const pt = Math.max(targets, this.positions32.length / 3);
    this.positions32 = new Float32Array(3 * pt);
    this.rows32 = new Float32Array(3 * (pt + 1));
    this.pointMap = new Int32Array(pt);
    return this;
  }

  cubicWeightsFrom(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives: boolean): void {
    if (P <= 0) return;
    if (!(from >= 0 && from + P < this.pointStride)) throw new RangeError(`cubicWeightsFrom: rows ${from}+${P} exceed the reserved capacity`);
    this.weightsFrom(this.pointCoords, axis * this.pointStride + from, axis, kind, P, last, derivatives);
  }

  finish(from: number, P: number): void {
    if (P <= 0) return;
    if (!(from >= 0 && from + P <= this.pointStride && P <= this.stride)) throw new RangeError(`finish: rows ${from}+${P} exceed the reserved capacity`);
    finishReference(P, from, this.pointRest, this.pointStride, this.out, this.stride, this.pointIndex, this.positions32);
  }

  finishRows(from: number, P: number): void {
    if (P <= 0) return;
    if (!(from >= 0 && from + P <= this.pointStride && 3 * (from + P) <= this.rows32.length && P <= this.stride)) {
      throw new RangeError(`finishRows: rows ${from}+${P} exceed the reserved capacity`);
    }
    const out = this.out, st = this.stride, R = this.pointRest, S = this.pointStride, dst = this.rows32;
    for (let e = 0; e < P; e++) {
      const r = from + e;
      dst[3 * r] = R[r] + out[e]; dst[3 * r + 1] = R[S + r] + out[st + e]; dst[3 * r + 2] = R[2 * S + r] + out[2 * st + e];
    }
  }

  gather(targets: number): void {
    const map = this.pointMap, src = this.rows32, dst = this.positions32, rows = src.length / 3;
    if (!(targets <= map.length)) throw new RangeError(`gather: ${targets} points exceed the reserved capacity`);
    for (let i = 0; i < targets; i++) {
      const r = map[i];
      if (!(r >= 0 && r < rows)) throw new RangeError(`gather: row ${r} out of range`);
      dst[3 * i] = src[3 * r]; dst[3 * i + 1] = src[3 * r + 1]; dst[3 * i + 2] = src[3 * r + 2];
    }
  }

  cubicWeightsFrom32(axis: number, kind: CubicKind, from: number, P: number, last: number, derivatives = false): void {
    if (P <= 0) return;
    this.cubicWeightsFrom(axis, kind, from, P, last, derivatives);
    this.weightsTo32(axis, 4, P, derivatives);
  }

  bernsteinWeightsFrom32(axis: number, from: number, P: number, n: number): void {
    if (P <= 0) return;
    if (!(from >= 0 && from + P < this.pointStride && P <= this.stride)) throw new RangeError(`bernsteinWeightsFrom32: rows ${from}+${P} exceed the reserved capacity`);
    const d = n - 1;
    if (this.binomDegree !== d) {
      this.binom = binomialInto(new Float64Array(n), d);
      this.rPow = new Float64Array(n);
      this.binomDegree = d;
    }
    const C = this.pointCoords, at = axis * this.pointStride + from;
    const w = axis === 0 ? this.wx : axis === 1 ? this.wy : this.wz;
    for (let p = 0; p < P; p++) bernsteinWeightsReference(d, this.binom, this.rPow, C[at + p], w, p, this.stride);
    this.weightsTo32(axis, n, P);
    // as the wasm kernel: weights under 2^-36 become 0 (no denormal products of three weights and a node value)
    const w32 = axis === 0 ? this.wx32 : axis === 1 ? this.wy32 : this.wz32, st = this.stride;
    for (let a = 0; a < n; a++) for (let p = 0; p < P; p++) if (!(w[a * st + p] >= 2 ** -36)) w32[a * st + p] = 0;
  }

  weightsTo32(axis: number, rows: number, P: number, derivatives = false): void {
    const src = axis === 0 ? this.wx : axis === 1 ? this.wy : this.wz;
    const dst = axis === 0 ? this.wx32 : axis === 1 ? this.wy32 : this.wz32;
    const st = this.stride;
    if (!(P <= st && rows * st <= src.length && (!derivatives || this.cd))) throw new RangeError(`weightsTo32: ${rows} rows of ${P} points exceed the reserved capacity`);
    for (let a = 0; a < rows; a++) for (let p = 0; p < P; p++) dst[a * st + p] = src[a * st + p];
    if (!derivatives) return;
    const ds = axis === 0 ? this.dx : axis === 1 ? this.dy : this.dz;
    const dd = axis === 0 ? this.dx32 : axis === 1 ? this.dy32 : this.dz32;
    for (let a = 0; a < rows; a++) for (let p = 0; p < P; p++) dd[a * st + p] = ds[a * st + p];
  }

  contract32(P: number, mx: number, my: number, mz: number): void {
    contract32Reference(P, mx, my, mz, this.stride, this.wx32, this.wy32, this.wz32, this.block32, this.out32);
  }

  contractWithDerivatives32(P: number, mx: number, my: number, mz: number): void {
    contractWithDerivatives32Reference(P, mx, my, mz, this.stride, this.wx32, this.wy32, this.wz32,
      this.dx32, this.dy32, this.dz32, this.block32, this.out32);
  }

  finish32(from: number, P: number): void {
    if (P <= 0) return;
    if (!(from >= 0 && from + P <= this.pointStride && P <= this.stride)) throw new RangeError(`finish32: rows ${from}+${P} exceed the reserved capacity`);
    finishReference(P, from, this.pointRest, this.pointStride, this.out32, this.stride, this.pointIndex, this.positions32);
  }

  finishRows32(from: number, P: number): void {
    if (P <= 0) return;
    if (!(from >= 0 && from + P <= this.pointStride && 3 * (from + P) <= this.rows32.length && P <= this.stride)) {
      throw new RangeError(`finishRows32: rows ${from}+${P} exceed the reserved capacity`);
    }
    const out = this.out32, st = this.stride, R = this.pointRest, S = this.pointStride, dst = this.rows32;
    for (let e = 0; e < P; e++) {
      const r = from + e;
      dst[3 * r] = R[r] + out[e]; dst[3 * r + 1] = R[S + r] + out[st + e]; dst[3 * r + 2] = R[2 * S + r] + out[2 * st + e];
    }
  }

  private weightsFrom(coords: Float64Array, at: number, axis: number, kind: CubicKind, P: number, last: number, derivatives: boolean): void {
    const w = axis === 0 ? this.wx : axis === 1 ? this.wy : this.wz;
    const d = derivatives ? (axis === 0 ? this.dx : axis === 1 ? this.dy : this.dz) : null;
    for (let p = 0; p < P; p++) cubicWeightsReference(kind, last, coords[at + p], w, d, p, this.stride);
  }

  /** Lets go of the arrays: every view becomes empty, and the next reserve starts from nothing. */
  dispose(): void {
    this.stride = 0; this.pointStride = 0;
    this.cx = this.cy = this.cz = 0; this.cd = false;
    this.wx = this.wy = this.wz = this.dx = this.dy = this.dz = this.block = this.out = EMPTY;
    this.wx32 = this.wy32 = this.wz32 = this.dx32 = this.dy32 = this.dz32 = this.block32 = this.out32 = EMPTY_F32;
    this.pointCoords = this.pointRest = EMPTY;
    this.pointIndex = this.pointMap = EMPTY_I32;
    this.positions32 = this.rows32 = EMPTY_F32;
    this.disposed = true;
  }

  contract(P: number, mx: number, my: number, mz: number): void {
    contractReference(P, mx, my, mz, this.stride, this.wx, this.wy, this.wz, this.block, this.out);
  }

  contractWithDerivatives(P: number, mx: number, my: number, mz: number): void {
    contractWithDerivativesReference(P, mx, my, mz, this.stride,
      this.wx, this.wy, this.wz, this.dx, this.dy, this.dz, this.block, this.out);
  }
}
