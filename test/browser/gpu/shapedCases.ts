import { FULL_TURN, Lattice, localToWorld, type AxisBases, type LatticeShapeInput, type OutsideMode, type Vec3 } from '../../../src/core/index.js';
import { skewedFrame } from '../../core/helpers.js';
import { diagonalOf, type AgreementCase, type makeCase } from './agreementCases.js';

/** The offsets the special points take across the axis, a pole, the seam or a knot (float64 world points, then float32). */
const NEAR = [0, 1e-9, -1e-9, 3e-8, -3e-8, 1e-5, -1e-5];
/** Polar distances from a sphere's south pole that float32 u resolves (1 − u well above its 6e-8 step). */
const SOUTH = [3e-3, 1e-2, 3e-2];

/**
 * Frame units (a, b, c) of points around a cylinder (ρ up to 1.3, heights −0.3..1.3, every angle) or a
 * sphere (r up to 1.3): half at random, half on or next to the axis, the centre, the poles, the seam
 * (θ = 0), a partial span's end faces and the angular knots.
 */
function shapedPoints(lattice: Lattice, random: () => number, n: number, reach = 0.3, specials = true): number[] {
  const shape = lattice.shape, ny = lattice.counts[1], out: number[] = [];
  const span = shape.kind === 'cylinder' ? shape.span : FULL_TURN;
  const near = (): number => NEAR[Math.floor(random() * NEAR.length)]!;
  for (let p = 0; p < n; p++) {
    // a hollow lattice's field is singular at the axis/centre inside its hole (J ~ 1/ρ, docs/gpu.md): stay ≥ r₀/2 off it
    const floor = shape.kind === 'box' ? 0 : shape.inner / 2;
    let rho = floor + (1 + reach - floor) * random(), theta = random() * FULL_TURN, h = random() * (1 + 2 * reach) - reach;
    const special = specials && p % 2 === 1 ? (p >> 1) % 4 : -1;
    if (special === 0) rho = Math.abs(shape.kind === 'box' ? 0 : shape.inner + near()); // the axis or the centre, or the inner wall
    else if (special === 1) theta = near(); // the seam (θ = 0)
    else if (special === 2) theta = (span === FULL_TURN ? Math.floor(random() * ny) * span / ny : span) + near(); // a knot, or a partial span's end
    else if (special === 3) {
      // next to a pole; float32 holds 1 − u only to 6e-8, so the south pole's points stay 3e-3 rad away (docs/gpu.md)
      h = shape.kind === 'sphere' ? (random() < 0.5 ? Math.abs(near()) : Math.PI - SOUTH[Math.floor(random() * SOUTH.length)]!) : [0, 1][Math.floor(random() * 2)]! + near();
    }
    if (shape.kind === 'sphere') {
      // h: the polar angle (special 3: next to a pole), else uniform
      const phi = special === 3 ? Math.min(Math.PI, Math.max(0, h)) : random() * Math.PI;
      out.push(...localToWorld(lattice.frame, [rho * Math.sin(phi) * Math.cos(theta), rho * Math.sin(phi) * Math.sin(theta), rho * Math.cos(phi)]));
    } else {
      out.push(...localToWorld(lattice.frame, [rho * Math.cos(theta), rho * Math.sin(theta), h]));
    }
  }
  return out;
}

function shapedLattice(random: () => number, shape: LatticeShapeInput, counts: Vec3, basis: AxisBases, outside: OutsideMode): Lattice {
  const lattice = new Lattice({ frame: skewedFrame(random), counts, shape, basis, outside });
  for (let q = 0; q < lattice.count; q++) {
    const p = lattice.getPoint(q);
    lattice.setPoint(q, [p[0] + 0.15 * (random() * 2 - 1), p[1] + 0.15 * (random() * 2 - 1), p[2] + 0.15 * (random() * 2 - 1)]);
  }
  return lattice;
}

/**
 * Cylinders (a full turn, a partial span, a hollow one) and spheres (solid and hollow), keep and extend:
 * the periodic angular axis, the tied axis/centre/pole rings and ∂(s,t,u)/∂X per point in the shader.
 */
export function shapedCases(random: () => number, cases: AgreementCase[], make: typeof makeCase): void {
  const shapes: [string, LatticeShapeInput, Vec3, AxisBases][] = [
    ['cylinder full turn', 'cylinder', [3, 8, 3], ['bernstein', 'bspline', 'bernstein']],
    ['cylinder span 1.4π', { kind: 'cylinder', span: 1.4 * Math.PI }, [4, 5, 3], ['catmull-rom', 'bspline', 'linear']],
    ['hollow cylinder r₀ 0.4', { kind: 'cylinder', inner: 0.4 }, [4, 6, 4], ['bspline', 'bspline', 'catmull-rom']],
    ['sphere', 'sphere', [3, 8, 5], ['bernstein', 'bspline', 'bernstein']],
    ['hollow sphere r₀ 0.3', { kind: 'sphere', inner: 0.3 }, [3, 6, 4], ['linear', 'bspline', 'catmull-rom']],
  ];
  for (const [name, shape, counts, basis] of shapes) {
    for (const outside of ['keep', 'extend'] as OutsideMode[]) {
      const lattice = shapedLattice(random, shape, counts, basis, outside);
      cases.push(make(`${name} ${counts.join('×')} ${basis.join('/')} ${outside}`, lattice, shapedPoints(lattice, random, 1000), random));
    }
  }
  // the falloff outside mode: the shaped shell (shapeFalloff.ts), points out past the cut-off. As the box's
  // falloff cases, no points at ±1e-9 of a face: the linear curve's ∇φ jumps there, and float32 (s,t,u) on a
  // local axis keeps ⌊x⌋, not which side of the face a point 1e-9 away is on
  const fades: [string, LatticeShapeInput, Vec3, AxisBases, 'smooth' | 'linear'][] = [
    ['cylinder full turn', 'cylinder', [3, 8, 3], ['bernstein', 'bspline', 'bernstein'], 'smooth'],
    ['cylinder span 1.4π', { kind: 'cylinder', span: 1.4 * Math.PI }, [4, 5, 3], ['catmull-rom', 'bspline', 'linear'], 'linear'],
    ['hollow sphere r₀ 0.3', { kind: 'sphere', inner: 0.3 }, [3, 6, 4], ['linear', 'bspline', 'catmull-rom'], 'smooth'],
  ];
  for (const [name, shape, counts, basis, curve] of fades) {
    const base = shapedLattice(random, shape, counts, basis, 'extend');
    const lattice = base.with({ outside: 'falloff', falloff: { distance: 0.25 * diagonalOf(base), curve } });
    cases.push(make(`falloff ${curve} ${name} ${counts.join('×')} ${basis.join('/')}`, lattice, shapedPoints(lattice, random, 1000, 0.8, false), random));
  }
  // the rest lattices are the identity: every point comes back as its rest bits (the test checks 'rest …' cases)
  for (const shape of ['cylinder', 'sphere'] as const) {
    const rest = new Lattice({ frame: skewedFrame(random), counts: [3, 6, 4], shape, outside: 'extend' });
    cases.push(make(`rest ${shape} 3×6×4 extend (identity)`, rest, shapedPoints(rest, random, 600), random));
  }
}
