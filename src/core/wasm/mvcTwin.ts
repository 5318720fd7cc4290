// The plain-JS twin of mvcKernels.wat (contract: mvcLayout.ts): the same operations in the same
// order as each of the kernel's two lanes, so the two agree bit for bit. Used where WebAssembly
// SIMD is unavailable, and as what the wasm is tested against.
import { ASIN_P, ASIN_Q, MVC_FAST_DET, MVC_FAST_SIN, type MvcCageRun, type MvcKernel } from './mvcLayout.js';

const [P0, P1, P2, P3, P4, P5] = ASIN_P;
const [Q1, Q2, Q3, Q4] = ASIN_Q;

/**
 * θ / sin θ of an edge from pa = sin(θ/2) = |u_a - u_b|/2 and pb = cos(θ/2) = |u_a + u_b|/2: θ/2 is
 * asin pa (pa ≤ 1/2), π/2 - asin pb (pb ≤ 1/2) or else π/4 + asin((pa - pb)/√2), so the arcsine
 * (fdlibm's rational form, asin x = x + x·P(x²)/Q(x²)) only sees |x| ≤ 1/2 and needs no square
 * root; its division and the one by sin θ = 2 pa pb are one.
 */
export function thetaOverSin(pa: number, pb: number): number {
  const a = pa <= 0.5, c = pb <= 0.5;
  const x = a ? pa : c ? pb : (pa - pb) * Math.SQRT1_2;
  const off = a ? 0 : c ? HALF_PI : QUARTER_PI;
  const z = x * x, z2 = z * z; // Estrin's scheme: shorter dependency chains than Horner's
  const num = z * ((P0 + z * P1) + z2 * ((P2 + z * P3) + z2 * (P4 + z * P5)));
  const den = (1 + z * Q1) + z2 * ((Q2 + z * Q3) + z2 * Q4);
  const r = x * den + x * num; // (asin x)·den
  const half = off * den + (c && !a ? -r : r); // (θ/2)·den
  return (2 * half) / (den * ((2 * pa) * pb));
}

const HALF_PI = Math.PI / 2, QUARTER_PI = Math.PI / 4;

export class MvcTwin implements MvcKernel {
  private scratch = new Float64Array(0);

  run(cage: MvcCageRun, points: Float64Array, W: Float64Array, S: Float64Array, flag: Uint8Array): void {
    const { vertices, values, vertexList, edgeEnds, faces, faceSigns, tol } = cage;
    const n = vertices.length / 3, edgeCount = edgeEnds.length / 2, faceCount = faces.length / 6;
    // per vertex ux uy uz 1/d and the weight; per edge c (3) and g (3)
    const need = 5 * n + 6 * edgeCount;
    if (this.scratch.length < need) this.scratch = new Float64Array(need);
    const U = this.scratch, E = 5 * n;
    for (let i = 0; i < points.length / 3; i++) {
      const x = points[3 * i], y = points[3 * i + 1], z = points[3 * i + 2];
      let flagged = false;
      for (let k = 0; k < vertexList.length; k++) {
        const j = vertexList[k], o = 5 * j;
        const dx = vertices[3 * j] - x, dy = vertices[3 * j + 1] - y, dz = vertices[3 * j + 2] - z;
        const d = Math.sqrt(dx * dx + dy * dy + dz * dz), inv = 1 / d;
        U[o] = dx * inv; U[o + 1] = dy * inv; U[o + 2] = dz * inv; U[o + 3] = inv; U[o + 4] = 0;
        if (d < tol) flagged = true;
      }
      for (let e = 0; e < edgeCount; e++) {
        const a = 5 * edgeEnds[2 * e], b = 5 * edgeEnds[2 * e + 1], o = E + 6 * e;
        const ax = U[a], ay = U[a + 1], az = U[a + 2], bx = U[b], by = U[b + 1], bz = U[b + 2];
        const ex = ax - bx, ey = ay - by, ez = az - bz, hx = ax + bx, hy = ay + by, hz = az + bz;
        const pa = 0.5 * Math.sqrt(ex * ex + ey * ey + ez * ez), pb = 0.5 * Math.sqrt(hx * hx + hy * hy + hz * hz);
        if ((2 * pa) * pb <= MVC_FAST_SIN) flagged = true;
        const f = thetaOverSin(pa, pb); // the robust form's scale (twice the mean vector's)
        const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
        U[o] = cx; U[o + 1] = cy; U[o + 2] = cz; U[o + 3] = cx * f; U[o + 4] = cy * f; U[o + 5] = cz * f;
      }
      for (let q = 0; q < faceCount; q++) {
        const a = 5 * faces[6 * q], b = 5 * faces[6 * q + 1], c = 5 * faces[6 * q + 2];
        const e0 = E + 6 * faces[6 * q + 3], e1 = E + 6 * faces[6 * q + 4], e2 = E + 6 * faces[6 * q + 5];
        const s0 = faceSigns[3 * q], s1 = faceSigns[3 * q + 1], s2 = faceSigns[3 * q + 2];
        const mx = s0 * U[e0 + 3] + s1 * U[e1 + 3] + s2 * U[e2 + 3];
        const my = s0 * U[e0 + 4] + s1 * U[e1 + 4] + s2 * U[e2 + 4];
        const mz = s0 * U[e0 + 5] + s1 * U[e1 + 5] + s2 * U[e2 + 5];
        const det = s0 * (U[a] * U[e0] + U[a + 1] * U[e0 + 1] + U[a + 2] * U[e0 + 2]);
        if (Math.abs(det) <= MVC_FAST_DET) flagged = true;
        const inv = 1 / det;
        const t0 = U[e0] * mx + U[e0 + 1] * my + U[e0 + 2] * mz;
        const t1 = U[e1] * mx + U[e1 + 1] * my + U[e1 + 2] * mz;
        const t2 = U[e2] * mx + U[e2 + 1] * my + U[e2 + 2] * mz;
        U[a + 4] += s0 * t0 * inv * U[a + 3];
        U[b + 4] += s1 * t1 * inv * U[b + 3];
        U[c + 4] += s2 * t2 * inv * U[c + 3];
      }
      let w = 0, sx = 0, sy = 0, sz = 0;
      for (let k = 0; k < vertexList.length; k++) {
        const j = vertexList[k], wj = U[5 * j + 4];
        w += wj; sx += wj * values[3 * j]; sy += wj * values[3 * j + 1]; sz += wj * values[3 * j + 2];
      }
      W[i] = w; S[3 * i] = sx; S[3 * i + 1] = sy; S[3 * i + 2] = sz;
      flag[i] = flagged ? 1 : 0;
    }
  }

  dispose(): void { this.scratch = new Float64Array(0); }
}
