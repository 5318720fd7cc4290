import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { nearestPoint, pointsInRect } from '../../shared/selection.js';

export interface PointerToolHost {
  readonly canvas: HTMLCanvasElement;
  readonly camera: THREE.Camera;
  readonly controls: OrbitControls;
  /** Control points projected to canvas CSS px: x, y, visible per point. */
  screenPoints(): Float32Array;
  pointWorld(index: number): THREE.Vector3;
  /** Whether a press now belongs to the gizmo. */
  gizmoWantsPointer(): boolean;
  /** A gizmo handle is being dragged (nothing is hovered then: no picking per pointer move). */
  gizmoDragging(): boolean;
  /** B-key box mode: the next plain drag draws a rectangle. */
  boxMode: boolean;
  /** Points can be picked at all (false in rest-lattice edit mode). */
  pickingEnabled(): boolean;
  isSelected(index: number): boolean;
  select(indices: number[], additive: boolean): void;
  toggle(index: number): void;
  clearSelection(): void;
  setHover(index: number): void;
  dragBegin(): void;
  dragMove(delta: THREE.Vector3): void;
  dragEnd(): void;
}

const CLICK_SLOP = 4; // px a press may move and still count as a click
export const PICK_TOLERANCE = 10; // px

/**
 * Hover, click-select, Shift+click toggle, box select (Shift+drag or B then drag) and dragging a picked
 * point in the view plane. Registered before OrbitControls' listener so it can switch orbiting off for
 * presses it owns.
 */
export class PointerTool {
  private readonly host: PointerToolHost;
  private readonly rect: HTMLDivElement;
  private state: 'idle' | 'box' | 'point' | 'empty' = 'idle';
  private downX = 0;
  private downY = 0;
  private shift = false;
  private picked = -1;
  private moved = false;
  private readonly plane = new THREE.Plane();
  private readonly raycaster = new THREE.Raycaster();
  private readonly startHit = new THREE.Vector3();
  private readonly hit = new THREE.Vector3();
  private readonly onDown: (e: PointerEvent) => void;
  private readonly onMove: (e: PointerEvent) => void;
  private readonly onUp: (e: PointerEvent) => void;

  constructor(host: PointerToolHost) {
    this.host = host;
    this.rect = document.createElement('div');
    this.rect.id = 'box-select';
    this.rect.hidden = true;
    document.body.appendChild(this.rect);
    this.onDown = (e) => this.down(e);
    this.onMove = (e) => this.move(e);
    this.onUp = (e) => this.up(e);
    host.canvas.addEventListener('pointerdown', this.onDown);
    host.canvas.addEventListener('pointermove', this.onMove);
    window.addEventListener('pointerup', this.onUp);
  }

  private local(e: PointerEvent): [number, number] {
    const r = this.host.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  private down(e: PointerEvent): void {
    if (e.button !== 0) return;
    if (this.host.gizmoWantsPointer()) return;
    const [x, y] = this.local(e);
    this.downX = x;
    this.downY = y;
    this.shift = e.shiftKey;
    this.moved = false;
    const picking = this.host.pickingEnabled();
    this.picked = picking ? nearestPoint(this.host.screenPoints(), x, y, PICK_TOLERANCE) : -1;
    if (picking && (e.shiftKey || this.host.boxMode) && (this.picked < 0 || this.host.boxMode)) {
      this.state = 'box';
      this.host.controls.enabled = false;
      this.host.canvas.setPointerCapture?.(e.pointerId);
    } else if (this.picked >= 0) {
      this.state = 'point';
      this.host.controls.enabled = false;
      this.host.canvas.setPointerCapture?.(e.pointerId);
    } else {
      this.state = 'empty';
    }
  }

  private move(e: PointerEvent): void {
    // a gizmo drag owns the pointer: no hover to pick, and no layout read (getBoundingClientRect) per step
    if (this.state === 'idle' && this.host.gizmoDragging()) return;
    const [x, y] = this.local(e);
    if (this.state === 'idle' || this.state === 'empty') {
      // the host decides whether a gizmo handle under the pointer wins over the point (Picking.setHover)
      if (this.state === 'idle' && this.host.pickingEnabled()) {
        this.host.setHover(nearestPoint(this.host.screenPoints(), x, y, PICK_TOLERANCE));
      }
      if (this.state === 'empty' && Math.hypot(x - this.downX, y - this.downY) > CLICK_SLOP) this.moved = true;
      return;
    }
    const far = Math.hypot(x - this.downX, y - this.downY) > CLICK_SLOP;
    if (this.state === 'box') {
      if (far) this.moved = true;
      const r = this.host.canvas.getBoundingClientRect();
      Object.assign(this.rect.style, {
        left: `${r.left + Math.min(x, this.downX)}px`, top: `${r.top + Math.min(y, this.downY)}px`,
        width: `${Math.abs(x - this.downX)}px`, height: `${Math.abs(y - this.downY)}px`,
      });
      this.rect.hidden = !this.moved;
      return;
    }
    // point drag
    if (!this.moved) {
      if (!far) return;
      this.moved = true;
      if (!this.host.isSelected(this.picked)) {
        if (this.shift) this.host.select([this.picked], true);
        else this.host.select([this.picked], false);
      }
      const start = this.host.pointWorld(this.picked);
      const normal = new THREE.Vector3();
      this.host.camera.getWorldDirection(normal);
      this.plane.setFromNormalAndCoplanarPoint(normal, start);
      if (!this.rayHit(this.downX, this.downY, this.startHit)) this.startHit.copy(start);
      this.host.dragBegin();
    }
    if (this.rayHit(x, y, this.hit)) this.host.dragMove(this.hit.clone().sub(this.startHit));
  }

  private rayHit(x: number, y: number, out: THREE.Vector3): boolean {
    const r = this.host.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2((x / r.width) * 2 - 1, -(y / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.host.camera);
    return this.raycaster.ray.intersectPlane(this.plane, out) !== null;
  }

  private up(e: PointerEvent): void {
    if (this.state === 'idle') return;
    const [x, y] = this.local(e);
    const state = this.state;
    this.state = 'idle';
    this.host.controls.enabled = true;
    if (state === 'box') {
      this.rect.hidden = true;
      if (this.moved) {
        const inside = pointsInRect(this.host.screenPoints(), { x0: this.downX, y0: this.downY, x1: x, y1: y });
        this.host.select(inside, this.shift);
        this.host.boxMode = false;
      } else if (this.picked >= 0) {
        this.host.toggle(this.picked);
      } else if (!this.shift) {
        this.host.clearSelection();
      }
      return;
    }
    if (state === 'point') {
      if (this.moved) this.host.dragEnd();
      else if (this.shift) this.host.toggle(this.picked);
      else this.host.select([this.picked], false);
      return;
    }
    if (state === 'empty' && !this.moved) this.host.clearSelection();
  }

  dispose(): void {
    this.host.canvas.removeEventListener('pointerdown', this.onDown);
    this.host.canvas.removeEventListener('pointermove', this.onMove);
    window.removeEventListener('pointerup', this.onUp);
    this.rect.remove();
  }
}
