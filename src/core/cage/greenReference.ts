// Green coordinates, written straight from Lipman, Levin and Cohen-Or, "Green Coordinates"
// (SIGGRAPH 2008), Algorithm 1 (3D) and GCTriInt, for faces oriented outward (counter-clockwise
// seen from outside). Slow and allocating on purpose: the reference for greenKernel.ts.
//
// Points on the cage take the limit from inside, which the paper's formula does not evaluate: a
// face whose plane holds the point contributes no φ there (its ∂G/∂n is zero, the principal
// value), and the jump of the double layer is the part of Σφ = 1 those faces are missing,
// given to the containing face's vertices by the point's barycentric coordinates.
// Points outside the cage (Σφ < ½: there Σφ → 0) are left where they are; see docs/cages.md.
import type { Vec3 } from '../types.js';
import type { Cage } from './cage.js';
import { cageDiagonal } from './cage.js';

/** Distances below this times the cage diagonal count as on a plane; also the degenerate-sub-triangle cut. */
export const GREEN_EPSILON = 1e-10;

export interface GreenCoordinates {
  /** One per cage vertex. */
  readonly phi: Float64Array;
  /** One per cage face. */
  readonly psi: Float64Array;
  /** False for a point outside the cage, which stays where it is. */
  readonly inside: boolean;
}

export function greenCoordinatesReference(cage: Cage, eta: Vec3): GreenCoordinates {
  const { vertices, triangles } = cage;
  const phi = new Float64Array(vertices.length / 3), psi = new Float64Array(triangles.length / 3);
  const tol = GREEN_EPSILON * cageDiagonal(vertices);
  let surface: { corners: number[]; bary: Vec3 } | null = null;
  for (let f = 0; f < psi.length; f++) {
    const corners = [triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2]];
    const v = corners.map((j) => sub([vertices[3 * j], vertices[3 * j + 1], vertices[3 * j + 2]], eta));
    const n = normalize(cross(sub(v[1], v[0]), sub(v[2], v[0])));
    const p = scale(n, dot(v[0], n));
    let sum = 0;
    for (let l = 0; l < 3; l++) {
      const s = Math.sign(dot(cross(sub(v[l], p), sub(v[(l + 1) % 3], p)), n));
      sum += s * gcTriInt(p, v[l], v[(l + 1) % 3], [0, 0, 0], tol);
    }
    const I = -Math.abs(sum);
    psi[f] = -I;
    if (Math.abs(dot(v[0], n)) <= tol) {
      // η in the face's plane: no φ (principal value); inside the closed face: η is on the cage
      const bary = barycentric(v, n);
      if (!surface && bary.every((b) => b >= -GREEN_EPSILON)) surface = { corners, bary };
      continue;
    }
    const II = [0, 1, 2].map((l) => gcTriInt([0, 0, 0], v[(l + 1) % 3], v[l], [0, 0, 0], tol));
    const N = [0, 1, 2].map((l) => normalize(cross(v[(l + 1) % 3], v[l])));
    let w = scale(n, I);
    for (let l = 0; l < 3; l++) w = add(w, scale(N[l], II[l]));
    for (let l = 0; l < 3; l++) {
      const next = N[(l + 1) % 3];
      phi[corners[l]] += dot(next, w) / dot(next, v[l]);
    }
  }
  let total = 0;
  for (let j = 0; j < phi.length; j++) total += phi[j];
  if (surface) {
    const missing = 1 - total;
    for (let l = 0; l < 3; l++) phi[surface.corners[l]] += missing * surface.bary[l];
    return { phi, psi, inside: true };
  }
  return { phi, psi, inside: total > 0.5 };
}

/**
 * The paper's GCTriInt: ∫ over the triangle (p, v1, v2) of -1/(4π‖ξ - η‖), for η over the plane
 * of that triangle at p. Zero for a degenerate triangle (p on the line v1v2, or at v1 or v2).
 */
export function gcTriInt(p: Vec3, v1: Vec3, v2: Vec3, eta: Vec3, tol: number): number {
  const a = sub(v2, v1), b = sub(p, v1), e = sub(p, v2);
  if (norm(b) <= tol || norm(e) <= tol || norm(cross(a, b)) <= tol * norm(a)) return 0;
  const alpha = Math.acos(clamp(dot(a, b) / (norm(a) * norm(b))));
  const beta = Math.acos(clamp(dot(sub(v1, p), sub(v2, p)) / (norm(b) * norm(e))));
  const lambda = dot(b, b) * Math.sin(alpha) ** 2;
  const c = dot(sub(p, eta), sub(p, eta));
  const sc = Math.sqrt(c), sl = Math.sqrt(lambda);
  const at = (theta: number): number => {
    const S = Math.sin(theta), C = Math.cos(theta);
    return (-Math.sign(S) / 2) * (2 * sc * Math.atan((sc * C) / Math.sqrt(lambda + S * S * c))
      + sl * Math.log(((2 * sl * S * S) / ((1 - C) ** 2)) * (1 - (2 * c * C) / (c * (1 + C) + lambda + Math.sqrt(lambda * lambda + lambda * c * S * S)))));
  };
  return (-1 / (4 * Math.PI)) * Math.abs(at(Math.PI - alpha) - at(Math.PI - alpha - beta) - sc * beta);
}

/**
 * The paper's per-face stretch s_f = sqrt(‖u'‖²‖v‖² - 2(u'·v')(u·v) + ‖v'‖²‖u‖²) / (sqrt(8)·area),
 * u, v the rest edges from the face's first corner and u', v' the posed ones: σ for a similarity of scale σ.
 */
export function greenStretchReference(cage: Cage, posed: ArrayLike<number>, f: number): number {
  const [i, j, k] = [cage.triangles[3 * f], cage.triangles[3 * f + 1], cage.triangles[3 * f + 2]];
  const at = (xyz: ArrayLike<number>, q: number): Vec3 => [xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2]];
  const u = sub(at(cage.vertices, j), at(cage.vertices, i)), v = sub(at(cage.vertices, k), at(cage.vertices, i));
  const u2 = sub(at(posed, j), at(posed, i)), v2 = sub(at(posed, k), at(posed, i));
  const area = norm(cross(u, v)) / 2;
  return Math.sqrt(dot(u2, u2) * dot(v, v) - 2 * dot(u2, v2) * dot(u, v) + dot(v2, v2) * dot(u, u)) / (Math.sqrt(8) * area);
}

/** Σ φ_i posed_i + Σ ψ_f s_f n'_f for a point inside; a point outside stays at `eta`. */
export function greenDeformReference(cage: Cage, posed: ArrayLike<number>, eta: Vec3): Vec3 {
  const { phi, psi, inside } = greenCoordinatesReference(cage, eta);
  if (!inside) return [eta[0], eta[1], eta[2]];
  let out: Vec3 = [0, 0, 0];
  for (let j = 0; j < phi.length; j++) out = add(out, scale([posed[3 * j], posed[3 * j + 1], posed[3 * j + 2]], phi[j]));
  for (let f = 0; f < psi.length; f++) {
    const [i, j, k] = [cage.triangles[3 * f], cage.triangles[3 * f + 1], cage.triangles[3 * f + 2]];
    const a: Vec3 = [posed[3 * i], posed[3 * i + 1], posed[3 * i + 2]];
    const n = normalize(cross(sub([posed[3 * j], posed[3 * j + 1], posed[3 * j + 2]], a), sub([posed[3 * k], posed[3 * k + 1], posed[3 * k + 2]], a)));
    out = add(out, scale(n, psi[f] * greenStretchReference(cage, posed, f)));
  }
  return out;
}

/** Barycentric coordinates of the origin's projection on the triangle v (relative to η), normal n. */
function barycentric(v: Vec3[], n: Vec3): Vec3 {
  const area = dot(cross(sub(v[1], v[0]), sub(v[2], v[0])), n);
  return [dot(cross(v[1], v[2]), n) / area, dot(cross(v[2], v[0]), n) / area, dot(cross(v[0], v[1]), n) / area];
}

function clamp(x: number): number { return Math.max(-1, Math.min(1, x)); }
function sub(a: Vec3, b: Vec3): Vec3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function add(a: Vec3, b: Vec3): Vec3 { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
function scale(a: Vec3, s: number): Vec3 { return [a[0] * s, a[1] * s, a[2] * s]; }
function dot(a: Vec3, b: Vec3): number { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a: Vec3, b: Vec3): Vec3 { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function norm(a: Vec3): number { return Math.hypot(a[0], a[1], a[2]); }
function normalize(a: Vec3): Vec3 { return scale(a, 1 / norm(a)); }
