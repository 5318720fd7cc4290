import { Lattice, type BasisKind, type Frame, type LatticeShapeInput, type OutsideMode, type Vec3 } from '../../../src/core/index.js';

/** A rotated round frame: S, T of length `radius` (θ = 0 and 90°), U of length `height` (the axis). */
export function roundFrame(random: () => number, radius: number, height: number): Frame {
  const q = [random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5];
  const l = Math.hypot(...q);
  const [w, x, y, z] = q.map((v) => v / l);
  const R = [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
  const col = (c: number, k: number): Vec3 => [R[0][c] * k, R[1][c] * k, R[2][c] * k];
  return { origin: [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1], axes: [col(0, radius), col(1, radius), col(2, height)] };
}

export interface ShapedSpec {
  shape: LatticeShapeInput;
  counts: Vec3;
  basis?: [BasisKind, BasisKind, BasisKind];
  outside?: OutsideMode;
  falloff?: { distance: number };
}

/** A shaped lattice with every control point moved at random by up to `amount`. */
export function randomShaped(random: () => number, spec: ShapedSpec, amount = 0.2): Lattice {
  const l = new Lattice({ frame: roundFrame(random, 1.3, 2), ...spec });
  for (let q = 0; q < l.count; q++) {
    const p = l.getPoint(q);
    l.setPoint(q, [p[0] + amount * (random() * 2 - 1), p[1] + amount * (random() * 2 - 1), p[2] + amount * (random() * 2 - 1)]);
  }
  return l;
}

/** The world point at frame units (a, b, c). */
export function atFrame(l: Lattice, a: number, b: number, c: number): Vec3 {
  const [S, T, U] = l.frame.axes, o = l.frame.origin;
  return [0, 1, 2].map((d) => o[d] + a * S[d] + b * T[d] + c * U[d]) as Vec3;
}

/** World points of a cylinder (frame units ρ·cos θ, ρ·sin θ, c) with ρ in [ρ0, ρ1], c in [c0, c1], θ over [θ0, θ1]. */
export function cylinderPoints(l: Lattice, random: () => number, n: number, rho: [number, number], c: [number, number], theta: [number, number] = [0, 2 * Math.PI]): Float64Array {
  const out = new Float64Array(3 * n);
  for (let p = 0; p < n; p++) {
    const r = rho[0] + random() * (rho[1] - rho[0]), h = c[0] + random() * (c[1] - c[0]), a = theta[0] + random() * (theta[1] - theta[0]);
    out.set(atFrame(l, r * Math.cos(a), r * Math.sin(a), h), 3 * p);
  }
  return out;
}

/** World points of a sphere at radius in [r0, r1] (frame units), uniform in direction. */
export function spherePoints(l: Lattice, random: () => number, n: number, radius: [number, number]): Float64Array {
  const out = new Float64Array(3 * n);
  for (let p = 0; p < n; p++) {
    const z = 2 * random() - 1, a = 2 * Math.PI * random(), s = Math.sqrt(1 - z * z);
    const r = radius[0] + random() * (radius[1] - radius[0]);
    out.set(atFrame(l, r * s * Math.cos(a), r * s * Math.sin(a), r * z), 3 * p);
  }
  return out;
}

export const CYLINDERS: ShapedSpec[] = [
  { shape: 'cylinder', counts: [4, 8, 4] },
  { shape: { kind: 'cylinder', inner: 0.3 }, counts: [3, 6, 5], basis: ['bspline', 'bspline', 'catmull-rom'] },
  { shape: 'cylinder', counts: [5, 5, 3], basis: ['linear', 'bspline', 'bernstein'] },
  { shape: { kind: 'cylinder', span: Math.PI }, counts: [4, 4, 4], basis: ['bernstein', 'bernstein', 'bernstein'] },
  { shape: { kind: 'cylinder', inner: 0.2, span: 1.5 * Math.PI }, counts: [4, 6, 4], basis: ['catmull-rom', 'bspline', 'linear'] },
];

export const SPHERES: ShapedSpec[] = [
  { shape: 'sphere', counts: [4, 8, 4] },
  { shape: { kind: 'sphere', inner: 0.4 }, counts: [3, 6, 5], basis: ['bspline', 'bspline', 'catmull-rom'] },
  { shape: 'sphere', counts: [4, 5, 6], basis: ['linear', 'bspline', 'linear'] },
];

export function describeSpec(spec: ShapedSpec): string {
  const shape = typeof spec.shape === 'string' ? spec.shape : `${spec.shape.kind} inner ${spec.shape.inner ?? 0} span ${(spec.shape.span ?? 2 * Math.PI).toFixed(3)}`;
  return `${shape} ${spec.counts.join('×')} ${spec.basis?.join('/') ?? 'default'}`;
}
