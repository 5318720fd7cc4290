import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { Vec3 } from '../../core/index.js';
import { GizmoTrim, type TransformControlsParts } from './gizmoTrim.js';

export type GizmoMode = 'translate' | 'rotate' | 'scale';

export interface GizmoCallbacks {
  /** A drag started. */
  begin(): void;
  /** The pivot moved: `matrix` maps positions at drag start to positions now (world). */
  change(matrix: THREE.Matrix4): void;
  /** The drag ended (one undo step). */
  end(): void;
}

/**
 * TransformControls on a pivot at the selection centroid (or the lattice centre in rest-edit mode).
 * Reports the transform since the drag began, so multi-point drags, rotation and scale about the centroid
 * all reduce to one matrix applied to the start positions.
 */
export class SelectionGizmo {
  readonly controls: TransformControls;
  readonly pivot = new THREE.Object3D();
  private readonly helper: THREE.Object3D;
  private readonly startInverse = new THREE.Matrix4();
  private readonly current = new THREE.Matrix4();
  private active = false;
  /** Only the current mode's groups in the scene; while a handle is dragged, only that handle and the drag lines. */
  private readonly trim: GizmoTrim;

  constructor(camera: THREE.Camera, dom: HTMLElement, scene: THREE.Scene, callbacks: GizmoCallbacks) {
    this.pivot.name = 'gizmo pivot';
    scene.add(this.pivot);
    this.controls = new TransformControls(camera, dom);
    this.controls.setSpace('world');
    this.controls.setSize(0.9);
    this.helper = this.controls.getHelper();
    scene.add(this.helper);
    this.trim = new GizmoTrim(this.controls as unknown as TransformControlsParts, this.controls.mode);
    this.controls.addEventListener('mode-changed', () => {
      this.trim.showMode(this.controls.mode);
      this.helper.updateMatrixWorld(); // the new mode's pick shapes are where the handles are before the next frame
    });
    this.controls.addEventListener('dragging-changed', (e) => {
      if ((e as unknown as { value: boolean }).value) this.trim.begin(this.controls.mode, this.controls.axis);
      else this.trim.end();
    });
    this.controls.addEventListener('mouseDown', () => {
      this.pivot.updateMatrixWorld(true);
      this.startInverse.copy(this.pivot.matrixWorld).invert();
      this.active = true;
      callbacks.begin();
    });
    this.controls.addEventListener('objectChange', () => {
      if (!this.active) return;
      this.pivot.updateMatrixWorld(true);
      this.current.multiplyMatrices(this.pivot.matrixWorld, this.startInverse);
      callbacks.change(this.current);
    });
    this.controls.addEventListener('mouseUp', () => {
      if (!this.active) return;
      this.active = false;
      callbacks.end();
    });
  }

  get dragging(): boolean {
    return this.active || this.controls.dragging;
  }

  /** True while the pointer is over a gizmo handle (a press there belongs to the gizmo). */
  get hovering(): boolean {
    return this.controls.object !== undefined && this.controls.axis !== null;
  }

  get mode(): GizmoMode {
    return this.controls.mode as GizmoMode;
  }

  setMode(mode: GizmoMode): void {
    this.controls.setMode(mode);
  }

  /**
   * The rotate and scale gizmos fill their middle with a handle (free rotation sphere, uniform scale
   * cube) that would swallow every press on a selected point: while the pointer is on a control point
   * (`onPoint`) those modes stand aside so the point drag wins. Translate keeps its small centre handle.
   */
  yieldToPoint(onPoint: boolean): void {
    if (this.dragging) return;
    const stand = onPoint && this.mode !== 'translate';
    this.controls.enabled = !stand;
    if (stand) this.controls.axis = null;
  }

  /** Gizmo axes: world, or lattice-local (the pivot turns with the lattice frame). */
  setSpace(space: 'world' | 'local'): void {
    this.controls.setSpace(space);
  }

  /**
   * Puts the pivot at `center` with no scale, turned by `orientation` (identity for world axes), and
   * shows the gizmo; null hides it. Ignored mid-drag.
   */
  place(center: Vec3 | null, orientation?: THREE.Quaternion): void {
    if (this.dragging) return;
    if (!center) {
      if (this.controls.object) this.controls.detach();
      return;
    }
    this.pivot.position.set(center[0], center[1], center[2]);
    if (orientation) this.pivot.quaternion.copy(orientation);
    else this.pivot.quaternion.identity();
    this.pivot.scale.set(1, 1, 1);
    this.pivot.updateMatrixWorld(true);
    if (this.controls.object !== this.pivot) this.controls.attach(this.pivot);
  }

  /** Gizmo handles in the scene now, per the current mode (the drag trims them; the test hook reads this). */
  handleCount(): number {
    return this.trim.handleCount(this.controls.mode);
  }

  dispose(): void {
    this.trim.end();
    this.controls.detach();
    this.controls.dispose();
    this.helper.removeFromParent();
    this.pivot.removeFromParent();
  }
}
