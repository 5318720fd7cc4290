// The plain-JS twin of greenKernels.wat (contract: greenLayout.ts): the same operations in the same
// order as each of the kernel's two lanes, so the two agree bit for bit. Used where WebAssembly
// SIMD is unavailable, and as what the wasm is tested against.
import { ATAN_T, GREEN_FACE_STRIDE, LN2_HI, LN2_LO, LOG_LG, PI_2_HI, PI_2_LO, PI_4_HI, PI_4_LO, PI_HI, PI_LO, TAN_PI_8, type GreenCageRun, type GreenKernel } from './greenLayout.js';

const [L1, L2, L3, L4, L5, L6, L7] = LOG_LG;
const [A0, A1, A2, A3, A4, A5, A6, A7, A8, A9, A10] = ATAN_T;
const INV_FOUR_PI = 1 / (4 * Math.PI);

/** log x for a positive normal x, as the kernel computes it: x = 2^k m (m in [√2/2, √2)) from its bits. */
export function logOf(x: number, bits: Float64Array, hi: Uint32Array): number {
  bits[0] = x;
  const h = hi[1];
  let k = (h >>> 20) - 1023;
  hi[1] = (h & 0xfffff) | 0x3ff00000;
  let m = bits[0];
  if (m > Math.SQRT2) { m = m * 0.5; k = k + 1; }
  const f = m - 1, hfsq = 0.5 * f * f, s = f / (2 + f), z = s * s, w = z * z;
  const t1 = w * (L2 + w * (L4 + w * L6)), t2 = z * (L1 + w * (L3 + w * (L5 + w * L7)));
  const R = t2 + t1;
  return k * LN2_HI - ((hfsq - (s * (hfsq + R) + k * LN2_LO)) - f);
}

/** atan2(y, x) for y ≥ 0, as the kernel computes it: one division, fdlibm's polynomial on |v| ≤ tan(π/8). */
export function atan2Of(y: number, x: number): number {
  const ax = Math.abs(x), swap = y > ax;
  const n = swap ? ax : y, d = swap ? y : ax, big = n > TAN_PI_8 * d;
  const v = big ? (n - d) / (n + d) : n / d;
  const oh = big ? PI_4_HI : 0, ol = big ? PI_4_LO : 0;
  const z = v * v, w = z * z;
  const s1 = z * (A0 + w * (A2 + w * (A4 + w * (A6 + w * (A8 + w * A10)))));
  const s2 = w * (A1 + w * (A3 + w * (A5 + w * (A7 + w * A9))));
  let a = oh - ((v * (s1 + s2) - ol) - v);
  if (swap) a = (PI_2_HI - a) + PI_2_LO;
  if (x < 0) a = (PI_HI - a) + PI_LO;
  return a;
}

export class GreenTwin implements GreenKernel {
  private scratch = new Float64Array(0);
  private readonly bits = new Float64Array(1);
  private readonly hi = new Uint32Array(this.bits.buffer);

  run(cage: GreenCageRun, points: Float64Array, T: Float64Array, S: Float64Array, flag: Uint8Array): void {
    const { vertices, values, edgeEnds, edgeDir, faces, faceData, near } = cage;
    const n = vertices.length / 3, edgeCount = edgeEnds.length / 2, faceCount = faces.length / 6;
    if (this.scratch.length < 4 * n + edgeCount) this.scratch = new Float64Array(4 * n + edgeCount);
    const P = this.scratch, E = 4 * n, bits = this.bits, hi = this.hi, near2 = near * near;
    for (let i = 0; i < points.length / 3; i++) {
      const x = points[3 * i], y = points[3 * i + 1], z = points[3 * i + 2];
      let flagged = false;
      for (let j = 0; j < n; j++) {
        const dx = vertices[3 * j] - x, dy = vertices[3 * j + 1] - y, dz = vertices[3 * j + 2] - z;
        const r = Math.sqrt(dx * dx + dy * dy + dz * dz);
        P[4 * j] = dx; P[4 * j + 1] = dy; P[4 * j + 2] = dz; P[4 * j + 3] = r;
        if (r <= near) flagged = true;
      }
      for (let e = 0; e < edgeCount; e++) {
        const a = 4 * edgeEnds[2 * e], b = 4 * edgeEnds[2 * e + 1];
        const ux = edgeDir[3 * e], uy = edgeDir[3 * e + 1], uz = edgeDir[3 * e + 2];
        const ta = P[a] * ux + P[a + 1] * uy + P[a + 2] * uz, tb = P[b] * ux + P[b + 1] * uy + P[b + 2] * uz;
        const Ra = P[a + 3], Rb = P[b + 3];
        const cx = P[a + 1] * uz - P[a + 2] * uy, cy = P[a + 2] * ux - P[a] * uz, cz = P[a] * uy - P[a + 1] * ux;
        const d2 = cx * cx + cy * cy + cz * cz;
        // greenKernel.greenEdgeTerms' three forms without cancellation, chosen per lane
        const first = ta >= 0, second = tb <= 0;
        const num = first ? Rb + tb : second ? Ra - ta : (Rb + tb) * (Ra - ta);
        const den = first ? Ra + ta : second ? Rb - tb : d2;
        if (!first && !second && d2 <= near2) flagged = true;
        P[E + e] = logOf(num / den, bits, hi);
      }
      let total = 0, sx = 0, sy = 0, sz = 0;
      for (let f = 0; f < faceCount; f++) {
        const oa = 4 * faces[6 * f], ob = 4 * faces[6 * f + 1], oc = 4 * faces[6 * f + 2], m = GREEN_FACE_STRIDE * f;
        const E0 = P[E + faces[6 * f + 3]], E1 = P[E + faces[6 * f + 4]], E2 = P[E + faces[6 * f + 5]];
        const v0x = P[oa], v0y = P[oa + 1], v0z = P[oa + 2], r0 = P[oa + 3];
        const v1x = P[ob], v1y = P[ob + 1], v1z = P[ob + 2], r1 = P[ob + 3];
        const v2x = P[oc], v2y = P[oc + 1], v2z = P[oc + 2], r2 = P[oc + 3];
        const nx = faceData[m], ny = faceData[m + 1], nz = faceData[m + 2];
        const h = Math.abs(v0x * nx + v0y * ny + v0z * nz);
        if (h <= near) flagged = true;
        const t0 = v0x * faceData[m + 3] + v0y * faceData[m + 4] + v0z * faceData[m + 5];
        const t1 = v1x * faceData[m + 6] + v1y * faceData[m + 7] + v1z * faceData[m + 8];
        const t2 = v2x * faceData[m + 9] + v2y * faceData[m + 10] + v2z * faceData[m + 11];
        const q0x = v1y * v0z - v1z * v0y, q0y = v1z * v0x - v1x * v0z, q0z = v1x * v0y - v1y * v0x;
        const q1x = v2y * v1z - v2z * v1y, q1y = v2z * v1x - v2x * v1z, q1z = v2x * v1y - v2y * v1x;
        const q2x = v0y * v2z - v0z * v2y, q2y = v0z * v2x - v0x * v2z, q2z = v0x * v2y - v0y * v2x;
        // det(v0, v1, v2) = -(q1 · v0); the solid angle's tan(Ω/2) = det / denom (van Oosterom–Strackee)
        const det = -(q1x * v0x + q1y * v0y + q1z * v0z);
        const denom = r0 * r1 * r2 + (v0x * v1x + v0y * v1y + v0z * v1z) * r2 + (v0x * v2x + v0y * v2y + v0z * v2z) * r1 + (v1x * v2x + v1y * v2y + v1z * v2z) * r0;
        const omega = 2 * atan2Of(Math.abs(det), denom);
        const psi = (t0 * E0 + t1 * E1 + t2 * E2 - h * omega) * INV_FOUR_PI;
        const k0 = E0 * faceData[m + 12], k1 = E1 * faceData[m + 13], k2 = E2 * faceData[m + 14];
        const wx = -psi * nx - k0 * q0x - k1 * q1x - k2 * q2x;
        const wy = -psi * ny - k0 * q0y - k1 * q1y - k2 * q2y;
        const wz = -psi * nz - k0 * q0z - k1 * q1z - k2 * q2z;
        // corner l's share: (q_l+1 · w) / (q_l+1 · v_l), and every q_l+1 · v_l is -det
        const inv = -1 / det;
        const g0 = (q1x * wx + q1y * wy + q1z * wz) * inv, g1 = (q2x * wx + q2y * wy + q2z * wz) * inv, g2 = (q0x * wx + q0y * wy + q0z * wz) * inv;
        total = total + ((g0 + g1) + g2);
        const a = 3 * faces[6 * f], b = 3 * faces[6 * f + 1], c = 3 * faces[6 * f + 2];
        sx = sx + (((g0 * values[a] + g1 * values[b]) + g2 * values[c]) + psi * faceData[m + 15]);
        sy = sy + (((g0 * values[a + 1] + g1 * values[b + 1]) + g2 * values[c + 1]) + psi * faceData[m + 16]);
        sz = sz + (((g0 * values[a + 2] + g1 * values[b + 2]) + g2 * values[c + 2]) + psi * faceData[m + 17]);
      }
      T[i] = total; S[3 * i] = sx; S[3 * i + 1] = sy; S[3 * i + 2] = sz;
      flag[i] = flagged ? 1 : 0;
    }
  }

  dispose(): void { this.scratch = new Float64Array(0); }
}
