import * as THREE from 'three';
import type { Vec3 } from '../../../core/index.js';
import type { Constraint, ModalState } from './modalState.js';
import { typedValue } from './modalState.js';

/** Snap increments with Ctrl held: grab in world units, rotate in degrees, scale factor. */
export const SNAP = { grab: 0.1, rotate: 5, scale: 0.1 } as const;

/** What the mouse says, in the terms each transform needs (the tool measures these). */
export interface ModalInput {
  /** Pivot (world). */
  pivot: Vec3;
  /** The three constraint axes for world (identity) or lattice-local space: unit vectors. */
  axes: readonly [THREE.Vector3, THREE.Vector3, THREE.Vector3];
  /** Unit vector from the pivot towards the viewer. */
  towardViewer: THREE.Vector3;
  /** Mouse rays at the start and now. */
  startRay: THREE.Ray;
  ray: THREE.Ray;
  /** Pivot, start mouse and mouse now in screen px (y down). */
  pivotScreen: [number, number];
  startScreen: [number, number];
  screen: [number, number];
  snap: boolean;
}

export interface ModalResult {
  /** Column-major 4x4: start positions -> now. */
  matrix: THREE.Matrix4;
  /** The amount for the header line (delta, degrees or factor). */
  amount: string;
  /** The transform at proportional strength w in [0, 1]. */
  atWeight(w: number): THREE.Matrix4;
}

function round(v: number, step: number): number {
  return Math.round(v / step) * step;
}

function fmt(v: number): string {
  const s = v.toFixed(4);
  return s === '-0.0000' ? '0.0000' : s;
}

/** Where a ray meets the line through `p` along unit `dir` (the point on the line closest to the ray). */
export function closestOnLine(ray: THREE.Ray, p: THREE.Vector3, dir: THREE.Vector3, out: THREE.Vector3): THREE.Vector3 {
  const w = new THREE.Vector3().subVectors(p, ray.origin);
  const b = dir.dot(ray.direction);
  const denom = 1 - b * b;
  if (denom < 1e-9) return out.copy(p); // axis along the view ray: no movement
  const t = (b * ray.direction.dot(w) - dir.dot(w)) / denom;
  return out.copy(p).addScaledVector(dir, t);
}

function planeHit(ray: THREE.Ray, p: THREE.Vector3, normal: THREE.Vector3, out: THREE.Vector3): THREE.Vector3 {
  const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, p);
  return ray.intersectPlane(plane, out) ?? out.copy(p);
}

/** The grab delta (world) for the mouse, constraint and snapping, or the typed amount. */
export function grabDelta(state: ModalState, input: ModalInput): THREE.Vector3 {
  const c = state.constraint;
  const typed = typedValue(state.typed);
  const pivot = new THREE.Vector3(...input.pivot);
  if (typed !== null) {
    if (!c) return input.axes[0].clone().multiplyScalar(typed);
    if (!c.plane) return input.axes[c.axis].clone().multiplyScalar(typed);
    const d = new THREE.Vector3();
    for (let a = 0; a < 3; a++) if (a !== c.axis) d.addScaledVector(input.axes[a]!, typed);
    return d;
  }
  const a = new THREE.Vector3(), b = new THREE.Vector3();
  if (c && !c.plane) {
    const dir = input.axes[c.axis];
    closestOnLine(input.startRay, pivot, dir, a);
    closestOnLine(input.ray, pivot, dir, b);
  } else {
    const normal = c ? input.axes[c.axis] : input.towardViewer;
    planeHit(input.startRay, pivot, normal, a);
    planeHit(input.ray, pivot, normal, b);
  }
  const d = b.sub(a);
  if (!input.snap) return d;
  if (c && !c.plane) return input.axes[c.axis].clone().multiplyScalar(round(d.dot(input.axes[c.axis]), SNAP.grab));
  // snap the components along the constraint space's axes (world axes when free)
  const out = new THREE.Vector3();
  for (let k = 0; k < 3; k++) {
    if (c && k === c.axis) continue;
    const axis = c ? input.axes[k]! : new THREE.Vector3().setComponent(k, 1);
    out.addScaledVector(axis, round(d.dot(axis), SNAP.grab));
  }
  return out;
}

/** Signed screen angle (radians, counter-clockwise as seen) from the start mouse to the mouse, about the pivot. */
export function screenAngle(pivot: [number, number], from: [number, number], to: [number, number]): number {
  const a0 = Math.atan2(-(from[1] - pivot[1]), from[0] - pivot[0]);
  const a1 = Math.atan2(-(to[1] - pivot[1]), to[0] - pivot[0]);
  let d = a1 - a0;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return d;
}

/** Rotation axis (unit, world) and angle (radians) for the mouse or the typed degrees. */
export function rotation(state: ModalState, input: ModalInput): { axis: THREE.Vector3; angle: number } {
  const c = state.constraint;
  const typed = typedValue(state.typed);
  const axis = c ? input.axes[c.axis].clone() : input.towardViewer.clone();
  if (typed !== null) return { axis, angle: THREE.MathUtils.degToRad(typed) };
  let angle = screenAngle(input.pivotScreen, input.startScreen, input.screen);
  // counter-clockwise on screen turns counter-clockwise as seen, whichever way the axis points
  if (axis.dot(input.towardViewer) < 0) angle = -angle;
  if (input.snap) angle = THREE.MathUtils.degToRad(round(THREE.MathUtils.radToDeg(angle), SNAP.rotate));
  return { axis, angle };
}

/** Scale factor: mouse distance to the pivot on screen over the start's, or the typed factor. */
export function scaleFactor(state: ModalState, input: ModalInput): number {
  const typed = typedValue(state.typed);
  if (typed !== null) return typed;
  const d0 = Math.hypot(input.startScreen[0] - input.pivotScreen[0], input.startScreen[1] - input.pivotScreen[1]);
  const d1 = Math.hypot(input.screen[0] - input.pivotScreen[0], input.screen[1] - input.pivotScreen[1]);
  const f = d0 < 1 ? 1 : d1 / d0;
  return input.snap ? round(f, SNAP.scale) : f;
}

/** The linear part of a scale by `f` along the constraint (uniform without one). */
export function scaleMatrix(f: number, c: Constraint | null, axes: ModalInput['axes']): THREE.Matrix4 {
  if (!c) return new THREE.Matrix4().makeScale(f, f, f);
  const m = new THREE.Matrix4();
  const e = m.elements;
  // I + (f - 1) * sum over scaled axes of a a^T
  for (let k = 0; k < 3; k++) {
    if (c.plane ? k === c.axis : k !== c.axis) continue;
    const a = axes[k]!;
    const v = [a.x, a.y, a.z];
    for (let col = 0; col < 3; col++) for (let row = 0; row < 3; row++) e[col * 4 + row]! += (f - 1) * v[row]! * v[col]!;
  }
  return m;
}

/**
 * The transform the modal state and mouse give: start positions -> now, about the pivot. `atWeight(w)`
 * is the same transform at strength w (proportional editing, as Blender: grab by w × the delta, rotate
 * by w × the angle, scale by 1 + w × (factor − 1)); atWeight(1) equals `matrix`.
 */
export function modalMatrix(state: ModalState, input: ModalInput): ModalResult {
  const p = new THREE.Vector3(...input.pivot);
  const aboutPivot = (linear: THREE.Matrix4) => new THREE.Matrix4().makeTranslation(p.x, p.y, p.z).multiply(linear)
    .multiply(new THREE.Matrix4().makeTranslation(-p.x, -p.y, -p.z));
  let atWeight: (w: number) => THREE.Matrix4;
  let amount: string;
  if (state.kind === 'grab') {
    const d = grabDelta(state, input);
    atWeight = (w) => new THREE.Matrix4().makeTranslation(w * d.x, w * d.y, w * d.z);
    amount = `D ${fmt(d.x)} ${fmt(d.y)} ${fmt(d.z)} (${fmt(d.length())})`;
  } else if (state.kind === 'rotate') {
    const { axis, angle } = rotation(state, input);
    atWeight = (w) => aboutPivot(new THREE.Matrix4().makeRotationAxis(axis, w * angle));
    amount = `${THREE.MathUtils.radToDeg(angle).toFixed(2)}°`;
  } else {
    const f = scaleFactor(state, input);
    atWeight = (w) => aboutPivot(scaleMatrix(1 + w * (f - 1), state.constraint, input.axes));
    amount = `×${fmt(f)}`;
  }
  return { matrix: atWeight(1), amount, atWeight };
}
