import { describe, expect, it } from 'vitest';
import { fitLattice, type Lattice, type Vec3 } from '../../../src/core/index.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { StackBackend, StackBinding, type StackHints } from '../../../src/app/scene/latticeStack.js';

// points of a small cloud, two overlapping lattices each with a moved control point
function cloud(n = 60): Float32Array {
  const out = new Float32Array(3 * n);
  let s = 7;
  const r = () => { s = (s * 16807) % 2147483647; return s / 2147483647; };
  for (let i = 0; i < 3 * n; i++) out[i] = 2 * r() - 1;
  return out;
}

function lattices(points: Float32Array): [Lattice, Lattice] {
  const a = fitLattice(points, { counts: [3, 3, 3], padding: 0.1 });
  a.setPoint(13, a.getPoint(13).map((v, c) => v + [0.3, -0.2, 0.1][c]!) as Vec3);
  const b = fitLattice(points, { counts: [4, 3, 3], padding: 0.3 });
  b.setPoint(5, b.getPoint(5).map((v, c) => v + [-0.1, 0.4, 0.2][c]!) as Vec3);
  return [a, b];
}

/** B(A(p)) by Lattice.evaluate, the stage output rounded to float32 as the buffers between stages hold it. */
function composed(ls: readonly Lattice[], p: Float32Array, i: number): Vec3 {
  let q: Vec3 = [p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!];
  for (const l of ls) q = l.evaluate(q).map(Math.fround) as Vec3;
  return q;
}

function worst(got: Float32Array, ls: readonly Lattice[], rest: Float32Array): number {
  let w = 0;
  for (let i = 0; i < rest.length / 3; i++) {
    const e = composed(ls, rest, i);
    for (let c = 0; c < 3; c++) w = Math.max(w, Math.abs(got[3 * i + c]! - e[c]!));
  }
  return w;
}

describe('StackBinding', () => {
  it('deforms by the first lattice, then the second on its output (B∘A, not A∘B)', () => {
    const rest = cloud();
    const [a, b] = lattices(rest);
    const out = { positions: new Float32Array(rest.length) };
    new StackBinding(() => [a, b], rest, undefined, undefined).evaluate(a, out);
    expect(worst(out.positions, [a, b], rest)).toBeLessThan(1e-6);
    // the order matters: A∘B is another shape
    expect(worst(out.positions, [b, a], rest)).toBeGreaterThan(1e-4);
    new StackBinding(() => [b, a], rest, undefined, undefined).evaluate(a, out);
    expect(worst(out.positions, [b, a], rest)).toBeLessThan(1e-6);
  });

  it('follows the live lattices: a point moved in the second lattice after binding shows on update', () => {
    const rest = cloud();
    const [a, b] = lattices(rest);
    const binding = new StackBinding(() => [a, b], rest, undefined, undefined);
    const out = { positions: new Float32Array(rest.length) };
    binding.evaluate(a, out);
    b.setPoint(20, b.getPoint(20).map((v) => v + 0.25) as Vec3);
    binding.update(b, [20], out);
    expect(worst(out.positions, [a, b], rest)).toBeLessThan(1e-6);
  });

  it('an update of a lattice not in the stack leaves the target as it is', () => {
    const rest = cloud();
    const [a, b] = lattices(rest);
    const binding = new StackBinding(() => [a], rest, undefined, undefined);
    const out = { positions: new Float32Array(rest.length) };
    binding.evaluate(a, out);
    const before = out.positions.slice();
    b.setPoint(1, [9, 9, 9]);
    binding.update(b, [1], out);
    expect(out.positions).toEqual(before);
  });

  it('an empty stack leaves the points at rest (bits unchanged), det J 1', () => {
    const rest = cloud();
    const [a] = lattices(rest);
    const out = { positions: new Float32Array(rest.length), detJ: new Float32Array(rest.length / 3) };
    new StackBinding(() => [], rest, undefined, undefined).evaluate(a, out);
    expect(out.positions).toEqual(rest);
    expect([...out.detJ].every((d) => d === 1)).toBe(true);
  });

  it('det J of the stack is the product of the stages (the chain rule), normals unit length', () => {
    const rest = cloud(20);
    const normals = new Float32Array(rest.length);
    for (let i = 0; i < normals.length; i += 3) normals[i + 1] = 1;
    const [a, b] = lattices(rest);
    const out = { positions: new Float32Array(rest.length), normals: new Float32Array(rest.length), detJ: new Float32Array(20) };
    new StackBinding(() => [a, b], rest, normals, undefined).evaluate(a, out);
    for (let i = 0; i < 20; i++) {
      const p: Vec3 = [rest[3 * i]!, rest[3 * i + 1]!, rest[3 * i + 2]!];
      const mid = a.evaluate(p).map(Math.fround) as Vec3;
      const det = (m: Float64Array) => m[0]! * (m[4]! * m[8]! - m[5]! * m[7]!) - m[1]! * (m[3]! * m[8]! - m[5]! * m[6]!) + m[2]! * (m[3]! * m[7]! - m[4]! * m[6]!);
      expect(out.detJ[i]!).toBeCloseTo(det(a.jacobian(p)) * det(b.jacobian(mid)), 4);
      expect(Math.hypot(out.normals[3 * i]!, out.normals[3 * i + 1]!, out.normals[3 * i + 2]!)).toBeCloseTo(1, 5);
    }
  });
});

describe('StackBackend', () => {
  it('without stack hints, or with the stack [the bound lattice], binds as the inner backend', () => {
    const rest = cloud();
    const [a, b] = lattices(rest);
    const backend = new StackBackend(new CpuDeformBackend());
    expect(backend.bind(a, rest)).not.toBeInstanceOf(StackBinding);
    expect(backend.bind(a, rest, undefined, { stack: () => [a] } as StackHints)).not.toBeInstanceOf(StackBinding);
    const stacked = backend.bind(a, rest, undefined, { stack: () => [a, b] } as StackHints);
    expect(stacked).toBeInstanceOf(StackBinding);
    const out = { positions: new Float32Array(rest.length) };
    stacked.evaluate(a, out);
    expect(worst(out.positions, [a, b], rest)).toBeLessThan(1e-6);
    // a mesh bound to the other lattice alone follows that one, whatever lattice the deformer was told
    const other = backend.bind(a, rest, undefined, { stack: () => [b] } as StackHints);
    other.evaluate(a, out);
    expect(worst(out.positions, [b], rest)).toBeLessThan(1e-6);
  });
});
