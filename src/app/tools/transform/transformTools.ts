import * as THREE from 'three';
import type { Lattice, Vec3 } from '../../../core/index.js';
import { Cursor3D } from './cursor3d.js';
import { ModalTransform } from '../modal/modalTransform.js';
import type { ModalKind } from '../modal/modalState.js';
import { ViewCube } from '../../viewport/viewCube.js';
import type { Viewport } from '../../viewport/viewport.js';
import { viewPosition, type ViewName } from '../../viewport/views.js';
import { proportionalWeights } from '../../pointEdit/falloff.js';
import { allLocked, decodeLocks, encodeLocks, withLock, type LockAxis } from '../../pointEdit/locks.js';
import type { PointEditor } from '../../pointEdit/pointEditor.js';
import { DEFAULT_TRANSFORM, effectiveRadius, pivotFor, unitAxes, type TransformSettings } from './transformSettings.js';
import { restPositions } from '../../shared/latticeEdits.js';
import type { EditorEventHub } from '../../events/editorEvents.js';

/** What the transform tools need from the editor. */
export interface TransformToolsHost {
  readonly viewport: Pick<Viewport, 'canvas' | 'camera' | 'scene' | 'controls' | 'perspective' | 'orthographic'
    | 'requestRender' | 'setOrthographic' | 'isOrthographic'>;
  readonly points: PointEditor;
  lattice(): Lattice | null;
  selection(): number[];
  /** Control points in canvas CSS px. */
  screenPoints(): Float32Array;
  /** The model's root (the 3D cursor lands on it). */
  surface(): THREE.Object3D | null;
  /** Another drag owns the points (gizmo, pointer drag). */
  busy(): boolean;
  /** The locks changed (LatticeHelper shows them). */
  showLocks(locks: Uint8Array): void;
  /** Records one undo step (the locks are part of the document). */
  commit(label: string): void;
  /** Shows or hides the gizmo (hidden while a modal transform runs). */
  gizmoVisible(on: boolean): void;
}

const AXIS_NAMES = ['x', 'y', 'z'];
const AXES: Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/**
 * The artist's transform kit around the point editor: Blender's modal G/R/S, proportional editing
 * settings and weights, the pivot (median, individual, 3D cursor), per-point axis locks, the numpad
 * views, orthographic toggle, frame selected and the axis widget. The editor owns one and delegates.
 */
export class TransformTools {
  readonly settings: TransformSettings = { ...DEFAULT_TRANSFORM };
  readonly modal: ModalTransform;
  readonly cursor: Cursor3D;
  readonly viewCube: ViewCube;
  private readonly host: TransformToolsHost;
  private lockFlags: Uint8Array = new Uint8Array(0);
  private rest: { version: string; positions: Float64Array } | null = null;

  private readonly events: EditorEventHub;

  constructor(host: TransformToolsHost, events: EditorEventHub, widgetParent: HTMLElement) {
    this.host = host;
    this.events = events;
    const vp = host.viewport;
    this.modal = new ModalTransform({
      canvas: vp.canvas,
      camera: () => vp.camera,
      selection: () => host.selection(),
      points: host.points,
      pivot: () => this.pivot(),
      localAxes: () => {
        const l = host.lattice();
        const axes = l ? unitAxes(l.frame) : AXES;
        return axes.map((a) => new THREE.Vector3(...a)) as [THREE.Vector3, THREE.Vector3, THREE.Vector3];
      },
      proportional: () => this.proportional(),
      weights: (sel, radius) => this.weights(sel, radius),
      setRadius: (r) => { this.settings.radius = r; this.events.emit('changed'); this.events.emit('settingsChanged'); },
      busy: () => host.busy(),
      activeChanged: (on) => host.gizmoVisible(!on),
    }, events);
    this.cursor = new Cursor3D({
      canvas: vp.canvas,
      camera: () => vp.camera,
      screenPoints: () => host.screenPoints(),
      pointWorld: (i) => host.lattice()?.getPoint(i) ?? [0, 0, 0],
      surface: () => host.surface(),
      fallbackDepth: () => [vp.controls.target.x, vp.controls.target.y, vp.controls.target.z],
      placed: (p, on) => {
        this.events.emit('status', `3D cursor on ${on} (${p.map((v) => v.toFixed(3)).join(', ')})`);
        vp.requestRender();
        this.events.emit('changed');
        this.events.emit('settingsChanged');
      },
    }, vp.scene);
    this.viewCube = new ViewCube(widgetParent, { viewFrom: (v) => this.viewFrom(v), toggleOrthographic: () => this.toggleOrthographic() });
  }

  // ---------------------------------------------------------------- pivot and proportional

  /** The transform pivot for the current selection, or null with none. */
  pivot(): { point: Vec3; individual: boolean } | null {
    const l = this.host.lattice();
    return l ? pivotFor(this.settings.pivot, l, this.host.selection(), this.cursor.position) : null;
  }

  /** Proportional editing's radius when it is on, else null. */
  proportional(): { radius: number } | null {
    const l = this.host.lattice();
    if (!this.settings.proportional || !l) return null;
    return { radius: effectiveRadius(this.settings, l.frame) };
  }

  /** Falloff weights (per point) for `selection`, by rest-space distance; null when proportional is off. */
  weights(selection: readonly number[], radius?: number): Float64Array {
    const l = this.host.lattice()!;
    const key = `${l.counts.join()}|${JSON.stringify(l.frame)}`;
    if (!this.rest || this.rest.version !== key) this.rest = { version: key, positions: restPositions(l) };
    const r = radius ?? effectiveRadius(this.settings, l.frame);
    return proportionalWeights(new Float64Array(l.count), this.rest.positions, selection, r, this.settings.falloff);
  }

  /** Options for a gizmo or pointer drag's begin (proportional weights when on). */
  dragWeights(selection: readonly number[]): Float64Array | null {
    return this.proportional() ? this.weights(selection) : null;
  }

  startModal(kind: ModalKind): void {
    if (this.modal.start(kind)) this.events.emit('changed');
  }

  toggleProportional(): void {
    this.settings.proportional = !this.settings.proportional;
    this.events.emit('status', `Proportional editing ${this.settings.proportional ? 'on' : 'off'} (${this.settings.falloff})`);
    this.events.emit('changed');
    this.events.emit('settingsChanged');
  }

  /** Takes restored tool settings (a reload): the transform settings and the 3D cursor's place. */
  adoptSettings(settings: TransformSettings, cursor: Vec3): void {
    Object.assign(this.settings, settings);
    this.cursor.set(cursor);
    this.host.viewport.requestRender();
    this.events.emit('changed');
  }

  // ---------------------------------------------------------------- locks

  /** The locks (one bit per axis per point), sized to the lattice. */
  get locks(): Uint8Array {
    const n = this.host.lattice()?.count ?? 0;
    if (this.lockFlags.length !== n) {
      // a count change names other points: the locks go (as the selection does)
      this.lockFlags = new Uint8Array(n);
      this.host.showLocks(this.lockFlags);
    }
    return this.lockFlags;
  }

  /** The document's form of the locks ('' for none). */
  locksText(): string {
    return encodeLocks(this.locks);
  }

  /** Takes the locks from a document shown or restored. */
  adoptLocks(text: string | undefined): void {
    this.lockFlags = decodeLocks(text, this.host.lattice()?.count ?? 0);
    this.host.showLocks(this.lockFlags);
  }

  /** Whether every selected point has `axis` locked. */
  isLocked(axis: LockAxis): boolean {
    return allLocked(this.locks, this.host.selection(), axis);
  }

  /** Locks (or unlocks) `axis` on the selection, one undo step. `on` defaults to toggling. */
  setLock(axis: LockAxis, on = !this.isLocked(axis)): void {
    const sel = this.host.selection();
    if (sel.length === 0) { this.events.emit('status', 'Select control points first'); return; }
    const next = withLock(this.locks, sel, axis, on);
    if (!next) return;
    this.lockFlags = next;
    this.host.showLocks(next);
    this.host.commit(`${on ? 'Lock' : 'Unlock'} ${AXIS_NAMES[axis]}`);
    this.events.emit('status', `${on ? 'Locked' : 'Unlocked'} ${AXIS_NAMES[axis]} on ${sel.length} point${sel.length === 1 ? '' : 's'}`);
  }

  // ---------------------------------------------------------------- views

  viewFrom(view: ViewName): void {
    const { camera, controls } = this.host.viewport;
    const t = controls.target;
    const d = camera.position.distanceTo(t);
    camera.position.set(...viewPosition(view, [t.x, t.y, t.z], d));
    camera.lookAt(t);
    controls.update();
    this.host.viewport.requestRender();
    this.events.emit('status', `${view[0]!.toUpperCase()}${view.slice(1)} view (${this.host.viewport.isOrthographic ? 'orthographic' : 'perspective'})`);
  }

  toggleOrthographic(): void {
    const vp = this.host.viewport;
    vp.setOrthographic(!vp.isOrthographic);
    this.events.emit('status', vp.isOrthographic ? 'Orthographic view' : 'Perspective view');
    this.events.emit('changed');
  }

  /** Centres the view on the selection (the whole lattice with none), keeping the view direction. */
  frameSelected(): void {
    const l = this.host.lattice();
    if (!l) return;
    const sel = this.host.selection();
    const box = new THREE.Box3();
    const v = new THREE.Vector3();
    const indices = sel.length ? sel : Array.from({ length: l.count }, (_, i) => i);
    for (const i of indices) box.expandByPoint(v.fromArray(l.points, 3 * i));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const size = Math.max(...l.frame.axes.map((a) => Math.hypot(a[0], a[1], a[2])));
    const r = Math.max(sphere.radius, size * 0.3); // a single point: show its neighbourhood, not a close-up
    const vp = this.host.viewport;
    const { camera, controls } = vp;
    const dir = new THREE.Vector3().subVectors(camera.position, controls.target).normalize();
    const dist = (r / Math.sin(THREE.MathUtils.degToRad(vp.perspective.fov / 2))) * 1.05;
    controls.target.copy(sphere.center);
    camera.position.copy(sphere.center).addScaledVector(dir, dist);
    if (vp.isOrthographic) {
      vp.orthographic.zoom = vp.orthographic.top / (r * 1.05);
      vp.orthographic.updateProjectionMatrix();
    }
    controls.update();
    vp.requestRender();
    this.events.emit('status', sel.length ? `Framed ${sel.length} selected point${sel.length === 1 ? '' : 's'}` : 'Framed the lattice');
  }

  /** After each render: the axis widget follows the camera. */
  rendered(): void {
    this.viewCube.update(this.host.viewport.camera, this.host.viewport.isOrthographic);
  }

  dispose(): void {
    this.modal.dispose();
    this.cursor.dispose();
    this.viewCube.dispose();
  }
}

/** The lattice frame's orientation as a rotation (axes made orthonormal, x kept): the local gizmo's. */
export function latticeQuaternion(lattice: Lattice): THREE.Quaternion {
  const [a, b] = unitAxes(lattice.frame);
  const x = new THREE.Vector3(...a);
  const y = new THREE.Vector3(...b).addScaledVector(x, -x.dot(new THREE.Vector3(...b))).normalize();
  const z = new THREE.Vector3().crossVectors(x, y);
  return new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().makeBasis(x, y, z));
}
