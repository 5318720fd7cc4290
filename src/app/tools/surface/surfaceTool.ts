import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { DirectManipulation, type DragConstraint, type FreeSetSpec, type Lattice, type Vec3 } from '../../../core/index.js';
import { errorText } from '../../shared/errorText.js';
import type { PinSet } from '../../pins/pinSet.js';
import type { SurfaceMarkers } from '../../pins/surfaceMarkers.js';
import { nearestPoint } from '../../shared/selection.js';
import type { ModelTriangles } from '../../volume/modelTriangles.js';
import { VolumePreserver } from '../../volume/volumePreserver.js';
import { PICK_TOLERANCE } from '../pointer/pointerTool.js';
import { projectPoints } from '../../viewport/project.js';
import type { SurfaceHit, SurfacePicker } from './surfacePick.js';
import type { EditorEventHub } from '../../events/editorEvents.js';

export type FreeSetKind = 'all' | 'cells' | 'falloff';

/** The surface tool's panel settings (not part of the document). */
export interface SurfaceSettings {
  free: FreeSetKind;
  /** 'cells': the dragged point's cells grown by this many. */
  cells: number;
  /** 'falloff': radius as a fraction of the lattice's diagonal (so it suits any model size). */
  radius: number;
  preserveVolume: boolean;
}

export const DEFAULT_SURFACE_SETTINGS: SurfaceSettings = { free: 'all', cells: 1, radius: 0.5, preserveVolume: false };

/** What the surface tool needs from the editor. */
export interface SurfaceToolHost {
  readonly canvas: HTMLCanvasElement;
  readonly camera: THREE.Camera;
  readonly controls: OrbitControls;
  /** The surface tool is the current tool and a model is in. */
  active(): boolean;
  gizmoWantsPointer(): boolean;
  lattice(): Lattice;
  picker(): SurfacePicker | null;
  mesh(): ModelTriangles | null;
  /** The mesh encloses a volume (preserve volume is possible). */
  closed(): boolean;
  readonly pins: PinSet;
  readonly markers: SurfaceMarkers;
  /** These control points moved (the deformer is told them on the next frame). */
  moved(indices: ArrayLike<number>): void;
  /** The drag is complete: deform what is pending and record one undo step. */
  finish(label: string): void;
  /** Deform what is pending now, no undo step (a cancelled drag). */
  flush(): void;
  /** Pins were added or removed: one undo step. */
  pinsChanged(label: string): void;
  requestRender(): void;
}

interface Drag {
  session: DirectManipulation;
  plane: THREE.Plane;
  /** The picked point on the deformed surface at pointer-down. */
  start: THREE.Vector3;
  rest: Vec3;
  moved: boolean;
  downX: number;
  downY: number;
  changed: Set<number>;
  preserveEachStep: boolean;
  preserveAtEnd: boolean;
}

const CLICK_SLOP = 4;

/**
 * The surface tool (Hsu, Hughes & Kaufman 1992): hover shows the surface point under the cursor; a drag
 * moves that point with the cursor in the view plane, solving each step for the control points that put
 * it there while every pin stays put (a DirectManipulation session from pointer-down); Alt+click pins a
 * point or removes the pin under the cursor; Esc cancels a drag. Registered before OrbitControls.
 */
export class SurfaceTool {
  settings: SurfaceSettings = { ...DEFAULT_SURFACE_SETTINGS };
  /** The last drag step (tests compare the solved surface point with it). */
  lastDrag: { rest: Vec3; target: Vec3 } | null = null;
  private readonly host: SurfaceToolHost;
  private readonly preserver = new VolumePreserver();
  private readonly raycaster = new THREE.Raycaster();
  private hovered: SurfaceHit | null = null;
  private drag: Drag | null = null;
  private pressed = false;
  private readonly onDown = (e: PointerEvent) => this.down(e);
  private readonly onMove = (e: PointerEvent) => this.move(e);
  private readonly onUp = () => this.up();

  private readonly events: EditorEventHub;

  constructor(host: SurfaceToolHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
    host.canvas.addEventListener('pointerdown', this.onDown);
    host.canvas.addEventListener('pointermove', this.onMove);
    window.addEventListener('pointerup', this.onUp);
  }

  /** Mid-drag: undo waits for the release. */
  get dragging(): boolean {
    return this.drag !== null;
  }

  get hover(): SurfaceHit | null {
    return this.hovered;
  }

  /** The model or its lattice was replaced: forget the cached volume keeper. */
  modelChanged(): void {
    this.preserver.reset();
    this.setHover(null);
  }

  setHover(hit: SurfaceHit | null): void {
    this.hovered = hit;
    this.host.markers.setHover(hit ? hit.deformed : null);
    this.host.canvas.style.cursor = hit ? 'crosshair' : '';
    this.host.requestRender();
  }

  /** P: pins the hovered surface point. */
  pinHovered(): void {
    if (!this.host.active() || this.drag) return;
    if (!this.hovered) { this.events.emit('status', 'Hover the model to pin a point'); return; }
    this.host.pins.add(this.hovered.rest);
    this.host.pinsChanged('Add pin');
  }

  /** Esc: puts the lattice back where the drag started; true when a drag was cancelled. */
  cancel(): boolean {
    const d = this.drag;
    if (!d) return false;
    this.drag = null;
    this.host.controls.enabled = true;
    d.session.cancel();
    this.host.moved(Array.from(d.changed));
    this.host.flush();
    this.events.emit('status', 'Surface drag cancelled');
    return true;
  }

  private ray(e: PointerEvent): [number, number] {
    const r = this.host.canvas.getBoundingClientRect();
    const x = e.clientX - r.left, y = e.clientY - r.top;
    this.raycaster.setFromCamera(new THREE.Vector2((x / r.width) * 2 - 1, -(y / r.height) * 2 + 1), this.host.camera);
    return [x, y];
  }

  private pick(): SurfaceHit | null {
    return this.host.picker()?.pick(this.raycaster.ray) ?? null;
  }

  private down(e: PointerEvent): void {
    if (e.button !== 0 || !this.host.active() || this.host.gizmoWantsPointer() || this.drag) return;
    const [x, y] = this.ray(e);
    if (e.altKey) {
      this.pressed = true;
      this.host.controls.enabled = false;
      this.togglePinAt(x, y);
      return;
    }
    const hit = this.pick();
    if (!hit) return; // empty space: orbit as usual
    this.host.controls.enabled = false;
    this.host.canvas.setPointerCapture?.(e.pointerId);
    try {
      this.drag = this.startDrag(hit, x, y);
    } catch (error) {
      this.host.controls.enabled = true;
      this.events.emit('error', `Surface drag: ${errorText(error)}`);
    }
  }

  private togglePinAt(x: number, y: number): void {
    const r = this.host.canvas.getBoundingClientRect();
    const screen = projectPoints(this.host.markers.pinPositions, this.host.camera, r.width, r.height);
    const near = nearestPoint(screen, x, y, PICK_TOLERANCE);
    if (near >= 0) {
      this.host.pins.remove(near);
      this.host.pinsChanged('Remove pin');
      return;
    }
    const hit = this.pick();
    if (!hit) return;
    this.host.pins.add(hit.rest);
    this.host.pinsChanged('Add pin');
  }

  private freeSet(lattice: Lattice): FreeSetSpec {
    const s = this.settings;
    if (s.free === 'cells') return { kind: 'cells', cells: Math.max(0, Math.round(s.cells)) };
    if (s.free === 'falloff') return { kind: 'falloff', radius: Math.max(1e-9, s.radius * latticeDiagonal(lattice)) };
    return { kind: 'all' };
  }

  private startDrag(hit: SurfaceHit, x: number, y: number): Drag {
    const lattice = this.host.lattice();
    const pins = this.host.pins;
    const constraints: DragConstraint[] = [{ point: hit.rest }];
    for (let i = 0; i < pins.count; i++) constraints.push({ point: pins.get(i), pinned: true });
    const session = new DirectManipulation(lattice, constraints, { free: this.freeSet(lattice) });
    const start = new THREE.Vector3(...hit.deformed);
    const normal = new THREE.Vector3();
    this.host.camera.getWorldDirection(normal);
    const mesh = this.host.mesh();
    const preserve = this.settings.preserveVolume && !!mesh && this.host.closed();
    const eachStep = preserve && VolumePreserver.everyStep(mesh!.vertexCount);
    if (preserve) this.preserver.begin(mesh!, lattice);
    return {
      session, plane: new THREE.Plane().setFromNormalAndCoplanarPoint(normal, start), start, rest: hit.rest,
      moved: false, downX: x, downY: y, changed: new Set(), preserveEachStep: eachStep, preserveAtEnd: preserve && !eachStep,
    };
  }

  private move(e: PointerEvent): void {
    if (!this.host.active()) return;
    const [x, y] = this.ray(e);
    const d = this.drag;
    if (!d) {
      if (!this.pressed && !this.host.gizmoWantsPointer()) this.setHover(this.pick());
      return;
    }
    if (!d.moved && Math.hypot(x - d.downX, y - d.downY) <= CLICK_SLOP) return;
    d.moved = true;
    const onPlane = this.raycaster.ray.intersectPlane(d.plane, new THREE.Vector3());
    if (!onPlane) return;
    // the picked point follows the cursor: its start position plus the cursor's motion in the view plane
    const s = d.session.startPosition(0);
    const target: Vec3 = [s[0] + onPlane.x - d.start.x, s[1] + onPlane.y - d.start.y, s[2] + onPlane.z - d.start.z];
    try {
      const r = d.session.solve(target);
      this.note(d, r.changed);
      if (d.preserveEachStep) this.note(d, this.preserver.correct(this.host.mesh()!, this.host.lattice(), d.session.system));
    } catch (error) {
      this.events.emit('error', `Surface drag: ${errorText(error)}`);
      return;
    }
    this.lastDrag = { rest: d.rest, target };
    this.host.markers.setHover(target);
    this.host.requestRender();
  }

  private note(d: Drag, changed: ArrayLike<number>): void {
    for (let i = 0; i < changed.length; i++) d.changed.add(changed[i]!);
    this.host.moved(changed);
  }

  private up(): void {
    if (this.pressed) {
      this.pressed = false;
      this.host.controls.enabled = true;
      return;
    }
    const d = this.drag;
    if (!d) return;
    this.drag = null;
    this.host.controls.enabled = true;
    if (!d.moved) { d.session.cancel(); return; } // a click on the surface: nothing to record
    if (d.preserveAtEnd) {
      try {
        this.note(d, this.preserver.correct(this.host.mesh()!, this.host.lattice(), d.session.system));
      } catch (error) {
        this.events.emit('error', `Preserve volume: ${errorText(error)}`);
      }
    }
    this.host.finish('Surface drag');
  }

  dispose(): void {
    this.host.canvas.removeEventListener('pointerdown', this.onDown);
    this.host.canvas.removeEventListener('pointermove', this.onMove);
    window.removeEventListener('pointerup', this.onUp);
  }
}

function latticeDiagonal(lattice: Lattice): number {
  const p = lattice.points;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let a = 0; a < 3; a++) { lo[a] = Math.min(lo[a]!, p[i + a]!); hi[a] = Math.max(hi[a]!, p[i + a]!); }
  }
  return Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
}
