import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { Vec3 } from '../../../core/index.js';
import { DragAxes } from './dragAxes.js';
import { readPointerOncePerDrag } from './gizmoPointer.js';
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
 *
 * While a handle is dragged the gizmo is out of the frame, as in Blender: its layer leaves the scene (three.js
 * would otherwise recompute ~20 handle matrices and draw 4–5 objects per step), and `DragAxes` draws the
 * constraint axes instead. TransformControls reads only its drag
 * plane during a drag, which it placed at the press and which a drag along an axis, in a plane, or a
 * rotation or scale about the pivot never moves (the camera cannot orbit mid-drag).
 */
export class SelectionGizmo {
  readonly controls: TransformControls;
  readonly pivot = new THREE.Object3D();
  private readonly helper: THREE.Object3D;
  /** Holds the gizmo: out of the scene while a handle is dragged (three.js updates the matrices of every object in the graph, shown or not). */
  private readonly layer = new THREE.Group();
  private readonly scene: THREE.Scene;
  /** The constraint axes a drag shows in the gizmo's place. */
  readonly dragAxes = new DragAxes();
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
    this.scene = scene;
    readPointerOncePerDrag(this.controls, dom);
    this.helper = this.controls.getHelper();
    this.layer.name = 'gizmo layer';
    this.layer.add(this.helper);
    scene.add(this.layer, this.dragAxes);
    this.trim = new GizmoTrim(this.controls as unknown as TransformControlsParts, this.controls.mode);
    this.controls.addEventListener('mode-changed', () => {
      this.trim.showMode(this.controls.mode);
      this.helper.updateMatrixWorld(); // the new mode's pick shapes are where the handles are before the next frame
    });
    this.controls.addEventListener('dragging-changed', (e) => this.showDrag((e as unknown as { value: boolean }).value));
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
    if (this.controls.space !== space) this.controls.setSpace(space);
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

  /** Gizmo handles drawn now, per the current mode (none while dragging; the test hook reads this). */
  handleCount(): number {
    return this.layer.parent ? this.trim.handleCount(this.controls.mode) : 0;
  }

  /** Gizmo out, constraint axes in, for a drag (`on`); the gizmo back when it ends. */
  private showDrag(on: boolean): void {
    if (!on) {
      this.scene.add(this.layer);
      this.dragAxes.hide();
      return;
    }
    this.layer.removeFromParent();
    const c = this.controls;
    // the pivot's pose at the press (TransformControls keeps it; its typings leave it out)
    const start = c as unknown as { worldPositionStart: THREE.Vector3; worldQuaternionStart: THREE.Quaternion };
    // scale handles act in the pivot's axes whatever the space; TransformControls does the same
    const local = c.mode === 'scale' || c.space === 'local';
    this.dragAxes.show(c.axis, start.worldPositionStart, local ? start.worldQuaternionStart : new THREE.Quaternion(),
      c.camera as THREE.PerspectiveCamera | THREE.OrthographicCamera);
  }

  dispose(): void {
    this.controls.detach();
    this.controls.dispose();
    this.layer.removeFromParent();
    this.dragAxes.removeFromParent();
    this.dragAxes.dispose();
    this.pivot.removeFromParent();
  }
}
