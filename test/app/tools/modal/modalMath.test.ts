import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { closestOnLine, modalMatrix, scaleMatrix, screenAngle, type ModalInput } from '../../../../src/app/tools/modal/modalMath.js';
import type { ModalState } from '../../../../src/app/tools/modal/modalState.js';

const WORLD: ModalInput['axes'] = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];

/** A front view: camera on +z looking down -z, rays straight along -z through (x, y) (orthographic). */
function input(start: [number, number], now: [number, number], extra: Partial<ModalInput> = {}): ModalInput {
  const ray = (p: [number, number]) => new THREE.Ray(new THREE.Vector3(p[0], p[1], 10), new THREE.Vector3(0, 0, -1));
  return {
    pivot: [0, 0, 0], axes: WORLD, towardViewer: new THREE.Vector3(0, 0, 1),
    startRay: ray(start), ray: ray(now),
    // screen: x right, y down, 100 px per unit, pivot at (400, 300)
    pivotScreen: [400, 300], startScreen: [400 + 100 * start[0], 300 - 100 * start[1]], screen: [400 + 100 * now[0], 300 - 100 * now[1]],
    snap: false, ...extra,
  };
}
const apply = (m: THREE.Matrix4, p: [number, number, number]) => new THREE.Vector3(...p).applyMatrix4(m).toArray();
const state = (kind: ModalState['kind'], extra: Partial<ModalState> = {}): ModalState => ({ kind, constraint: null, typed: '', ...extra });
const X = { axis: 0 as const, plane: false, space: 'world' as const };

describe('modal transform maths', () => {
  it('grab follows the mouse in the view plane, along an axis only its component, in a plane the plane part', () => {
    const i = input([0.5, 0.5], [1.25, 0.75]);
    expect(apply(modalMatrix(state('grab'), i).matrix, [0, 0, 0])).toEqual([0.75, 0.25, 0]);
    expect(apply(modalMatrix(state('grab', { constraint: X }), i).matrix, [0, 0, 0])).toEqual([0.75, 0, 0]);
    const xy = { axis: 2 as const, plane: true, space: 'world' as const };
    expect(apply(modalMatrix(state('grab', { constraint: xy }), i).matrix, [0, 0, 0])).toEqual([0.75, 0.25, 0]);
    // snapping rounds to 0.1
    const s = apply(modalMatrix(state('grab', { constraint: X }), input([0, 0], [0.234, 0], { snap: true })).matrix, [0, 0, 0]);
    expect(s[0]).toBeCloseTo(0.2, 12);
  });

  it('a typed number wins over the mouse: exactly that far along the axis (world x when free)', () => {
    const i = input([0.5, 0.5], [3, 1]);
    const m = modalMatrix(state('grab', { constraint: { axis: 1, plane: false, space: 'world' }, typed: '-0.5' }), i).matrix;
    expect(apply(m, [1, 2, 3])).toEqual([1, 1.5, 3]);
    expect(apply(modalMatrix(state('grab', { typed: '2' }), i).matrix, [0, 0, 0])).toEqual([2, 0, 0]);
    const local = [new THREE.Vector3(0, 1, 0), new THREE.Vector3(-1, 0, 0), new THREE.Vector3(0, 0, 1)] as ModalInput['axes'];
    const ml = modalMatrix(state('grab', { constraint: { axis: 0, plane: false, space: 'local' }, typed: '1' }), { ...i, axes: local }).matrix;
    expect(apply(ml, [0, 0, 0])).toEqual([0, 1, 0]);
  });

  it('rotate turns about the view axis by the screen angle around the pivot; typed degrees about the constraint axis', () => {
    expect(screenAngle([0, 0], [1, 0], [0, -1])).toBeCloseTo(Math.PI / 2, 12); // screen y is down: up on screen is CCW
    const m = modalMatrix(state('rotate'), input([1, 0], [0, 1], { pivot: [0, 0, 0] })).matrix;
    const p = apply(m, [1, 0, 0]);
    expect(p[0]).toBeCloseTo(0, 12);
    expect(p[1]).toBeCloseTo(1, 12);
    const z90 = modalMatrix(state('rotate', { constraint: { axis: 2, plane: false, space: 'world' }, typed: '90' }), input([1, 0], [1, 0], { pivot: [1, 1, 0] })).matrix;
    const q = apply(z90, [2, 1, 5]);
    [1, 2, 5].forEach((v, k) => expect(q[k]).toBeCloseTo(v, 12));
    // an axis pointing away from the viewer: the same screen motion still turns the same way on screen
    const away = modalMatrix(state('rotate', { constraint: { axis: 2, plane: false, space: 'world' } }), input([1, 0], [0, 1], { towardViewer: new THREE.Vector3(0, 0, -1) })).matrix;
    expect(apply(away, [1, 0, 0])[1]).toBeCloseTo(-1, 12);
  });

  it('scale by the distance ratio to the pivot on screen; along an axis or in a plane only; typed factor', () => {
    const m = modalMatrix(state('scale'), input([0.5, 0], [1, 0], { pivot: [0, 0, 0] })).matrix;
    expect(apply(m, [1, 1, 1])).toEqual([2, 2, 2]);
    const ax = modalMatrix(state('scale', { constraint: X, typed: '3' }), input([1, 0], [1, 0], { pivot: [1, 0, 0] })).matrix;
    expect(apply(ax, [2, 1, 1])).toEqual([4, 1, 1]);
    const plane = scaleMatrix(2, { axis: 2, plane: true, space: 'world' }, WORLD);
    expect(apply(plane, [1, 1, 1])).toEqual([2, 2, 1]);
    const snapped = modalMatrix(state('scale', { constraint: null }), input([1, 0], [1.234, 0], { snap: true })).matrix;
    expect(apply(snapped, [1, 0, 0])[0]).toBeCloseTo(1.2, 12);
  });

  it('closestOnLine: the point on the line nearest a ray; an axis along the ray does not move', () => {
    const ray = new THREE.Ray(new THREE.Vector3(2, 3, 10), new THREE.Vector3(0, 0, -1));
    expect(closestOnLine(ray, new THREE.Vector3(0, 0, 0), new THREE.Vector3(1, 0, 0), new THREE.Vector3()).toArray()).toEqual([2, 0, 0]);
    expect(closestOnLine(ray, new THREE.Vector3(1, 1, 1), new THREE.Vector3(0, 0, 1), new THREE.Vector3()).toArray()).toEqual([1, 1, 1]);
  });
});

describe('proportional strength', () => {
  it('atWeight scales the delta, the angle and the factor; atWeight(1) is the matrix, atWeight(0) the identity', () => {
    const grab = modalMatrix(state('grab', { typed: '2' }), input([0, 0], [0, 0]));
    expect(apply(grab.atWeight(0.25), [0, 0, 0])).toEqual([0.5, 0, 0]);
    const rot = modalMatrix(state('rotate', { constraint: { axis: 2, plane: false, space: 'world' }, typed: '90' }), input([1, 0], [1, 0]));
    const half = apply(rot.atWeight(0.5), [1, 0, 0]);
    expect(half[0]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(half[1]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(rot.atWeight(1).elements).toEqual(rot.matrix.elements);
    const sc = modalMatrix(state('scale', { typed: '3' }), input([1, 0], [1, 0]));
    expect(apply(sc.atWeight(0.5), [1, 0, 0])).toEqual([2, 0, 0]);
    expect(apply(sc.atWeight(0), [1, 2, 3])).toEqual([1, 2, 3]);
  });
});
