import * as THREE from 'three';
import type { Vec3 } from '../../../core/index.js';
import type { PointEditor } from '../../pointEdit/pointEditor.js';
import { modalHeaderPlace } from './modalHeaderPlace.js';
import { modalMatrix, type ModalInput } from './modalMath.js';
import { modalHeader, modalKey, startModal, type ModalKind, type ModalState } from './modalState.js';
import type { EditorEventHub } from '../../events/editorEvents.js';

/** What a modal transform needs from the editor. */
export interface ModalHost {
  readonly canvas: HTMLCanvasElement;
  camera(): THREE.Camera;
  selection(): number[];
  points: Pick<PointEditor, 'begin' | 'preview' | 'end' | 'cancel' | 'setWeights' | 'active'>;
  /** The pivot (world) and whether each point transforms about itself; null without a selection. */
  pivot(): { point: Vec3; individual: boolean } | null;
  /** Unit lattice-local axes (world). */
  localAxes(): [THREE.Vector3, THREE.Vector3, THREE.Vector3];
  /** Proportional editing: null when off, else the radius and the weights for `selection` at `radius`. */
  proportional(): { radius: number } | null;
  weights(selection: readonly number[], radius: number): Float64Array;
  setRadius(radius: number): void;
  /** Another drag owns the points (gizmo, pointer drag). */
  busy(): boolean;
  /** A transform started (true) or ended (false): the gizmo hides meanwhile, as in Blender. */
  activeChanged(active: boolean): void;
}

const WORLD: [THREE.Vector3, THREE.Vector3, THREE.Vector3] = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
const LABELS: Record<ModalKind, string> = { grab: 'Grab points', rotate: 'Rotate points', scale: 'Scale points' };
const RADIUS_STEP = 1.15;
/** The header's distance from the canvas's top edge (below the message line) or, moved, its bottom edge. */
const HEADER_TOP = 48;
const HEADER_BOTTOM = 12;

/**
 * Blender's G / R / S: a grab/rotate/scale of the selection that follows the mouse until confirmed (Enter,
 * left click: one undo step) or cancelled (Esc, right click: the exact previous state, no step). Keys go
 * through the pure state machine (modalState.ts), mouse + state become a matrix (modalMath.ts), the point
 * editor applies it (weights, mirror, locks). While active it owns the window's keys, clicks and wheel
 * (capture listeners registered before the shortcuts and the orbit controls).
 */
export class ModalTransform {
  readonly header: HTMLDivElement;
  readonly circle: HTMLDivElement;
  private readonly host: ModalHost;
  private state: ModalState | null = null;
  private pivot: { point: Vec3; individual: boolean } = { point: [0, 0, 0], individual: false };
  private mouse: [number, number] = [0, 0];
  private startMouse: [number, number] = [0, 0];
  private snap = false;
  private indices: number[] = [];
  /** A right-click cancel: its contextmenu event must not open the browser menu. */
  private justEnded = false;
  private readonly raycaster = new THREE.Raycaster();
  private readonly listeners: [EventTarget, string, (e: Event) => void, AddEventListenerOptions][];

  private readonly events: EditorEventHub;

  constructor(host: ModalHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
    this.header = document.createElement('div');
    this.header.id = 'modal-header';
    this.header.setAttribute('role', 'status');
    this.header.hidden = true;
    Object.assign(this.header.style, {
      // one line centred over the canvas area, below the status message, clear of the axis widget and the
      // panel; update() moves it to the bottom while the selection is up in its band
      position: 'absolute', top: `${HEADER_TOP}px`, left: '50%', transform: 'translateX(-50%)',
      maxWidth: 'calc(100% - 240px)', width: 'max-content', zIndex: '20',
      whiteSpace: 'nowrap', overflow: 'hidden', textOverflow: 'ellipsis',
      background: 'rgba(20,22,26,0.88)', color: '#e8ecf2', font: '12px/1.4 system-ui, sans-serif',
      padding: '4px 10px', borderRadius: '4px', pointerEvents: 'none',
    });
    this.circle = document.createElement('div');
    this.circle.id = 'falloff-circle';
    this.circle.hidden = true;
    Object.assign(this.circle.style, {
      position: 'fixed', border: '1px dashed rgba(255,255,255,0.8)', borderRadius: '50%', pointerEvents: 'none', zIndex: '4',
    });
    (document.getElementById('app') ?? document.body).append(this.header);
    document.body.append(this.circle);
    const opts = { capture: true, passive: false };
    this.listeners = [
      [window, 'pointermove', (e) => this.onMove(e as PointerEvent), { capture: true }],
      [window, 'pointerdown', (e) => this.onDown(e as PointerEvent), opts],
      [window, 'pointerup', (e) => { if (this.active) this.swallow(e); }, opts],
      [window, 'contextmenu', (e) => { if (this.active || this.justEnded) e.preventDefault(); this.justEnded = false; }, opts],
      [window, 'wheel', (e) => this.onWheel(e as WheelEvent), opts],
      [window, 'keydown', (e) => this.onKey(e as KeyboardEvent), opts],
      [window, 'keyup', (e) => { if (this.active && (e as KeyboardEvent).key === 'Control') { this.snap = false; this.update(); } }, opts],
    ];
    for (const [t, type, f, o] of this.listeners) t.addEventListener(type, f, o);
  }

  get active(): boolean {
    return this.state !== null;
  }

  /** Starts `kind` on the selection at the current mouse position; false (and a hint) when it cannot. */
  start(kind: ModalKind): boolean {
    if (this.active) return false;
    const h = this.host;
    const sel = h.selection();
    const pivot = h.pivot();
    if (sel.length === 0 || !pivot) { this.events.emit('status', 'Select control points first'); return false; }
    if (h.busy() || h.points.active) return false;
    this.indices = sel;
    this.pivot = pivot;
    this.state = startModal(kind);
    this.startMouse = [...this.mouse];
    this.snap = false;
    const prop = h.proportional();
    h.points.begin(sel, { weights: prop ? h.weights(sel, prop.radius) : null });
    h.activeChanged(true);
    this.update();
    return true;
  }

  private swallow(e: Event): void {
    e.preventDefault();
    e.stopImmediatePropagation();
  }

  private local(e: { clientX: number; clientY: number }): [number, number] {
    const r = this.host.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  private onMove(e: PointerEvent): void {
    this.mouse = this.local(e);
    if (!this.active) return;
    this.snap = e.ctrlKey;
    this.update();
  }

  private onDown(e: PointerEvent): void {
    if (!this.active) return;
    this.swallow(e);
    if (e.button === 0) this.finish(true);
    else if (e.button === 2) this.finish(false);
  }

  private onWheel(e: WheelEvent): void {
    if (!this.active || !this.host.proportional()) return;
    this.swallow(e);
    this.changeRadius(e.deltaY < 0 ? RADIUS_STEP : 1 / RADIUS_STEP);
  }

  private onKey(e: KeyboardEvent): void {
    if (!this.active || !this.state) return;
    this.swallow(e);
    if (e.key === 'Control') { this.snap = true; this.update(); return; }
    const { state, effect } = modalKey(this.state, e);
    this.state = state;
    if (effect === 'confirm') this.finish(true);
    else if (effect === 'cancel') this.finish(false);
    else if (effect === 'radius-up') this.changeRadius(RADIUS_STEP);
    else if (effect === 'radius-down') this.changeRadius(1 / RADIUS_STEP);
    else if (effect === 'update') this.update();
  }

  private changeRadius(factor: number): void {
    const prop = this.host.proportional();
    if (!prop) return;
    const radius = prop.radius * factor;
    this.host.setRadius(radius);
    this.host.points.setWeights(this.host.weights(this.indices, radius));
    this.update();
  }

  private finish(confirm: boolean): void {
    if (!this.state) return;
    const kind = this.state.kind;
    this.state = null;
    this.justEnded = !confirm;
    this.header.hidden = true;
    this.circle.hidden = true;
    if (confirm) this.host.points.end(LABELS[kind]);
    else this.host.points.cancel();
    this.host.activeChanged(false);
    this.events.emit('status', confirm ? `${LABELS[kind]}: done` : `${LABELS[kind]}: cancelled`);
    this.events.emit('renderRequested');
  }

  /** Cancels a running transform (the editor is switching away). */
  abort(): void {
    this.finish(false);
  }

  private ray(p: [number, number]): THREE.Ray {
    const r = this.host.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2((p[0] / r.width) * 2 - 1, -(p[1] / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.host.camera());
    return this.raycaster.ray.clone();
  }

  private toScreen(p: THREE.Vector3): [number, number] {
    const r = this.host.canvas.getBoundingClientRect();
    const v = p.clone().project(this.host.camera());
    return [(v.x * 0.5 + 0.5) * r.width, (1 - (v.y * 0.5 + 0.5)) * r.height];
  }

  private update(): void {
    if (!this.state) return;
    const camera = this.host.camera();
    camera.updateMatrixWorld();
    const pivot = new THREE.Vector3(...this.pivot.point);
    const local = this.state.constraint?.space === 'local';
    const toward = new THREE.Vector3();
    camera.getWorldDirection(toward).negate();
    const input: ModalInput = {
      pivot: this.pivot.point,
      axes: local ? this.host.localAxes() : WORLD,
      towardViewer: toward,
      startRay: this.ray(this.startMouse),
      ray: this.ray(this.mouse),
      pivotScreen: this.toScreen(pivot),
      startScreen: this.startMouse,
      screen: this.mouse,
      snap: this.snap,
    };
    const { matrix, amount, atWeight } = modalMatrix(this.state, input);
    this.host.points.preview(matrix.elements, this.pivot.individual ? this.pivot.point : null, (w) => atWeight(w).elements);
    const prop = this.host.proportional();
    this.header.textContent = modalHeader(this.state, amount, prop);
    this.header.hidden = false;
    this.placeHeader(this.toScreen(pivot.clone().applyMatrix4(matrix)));
    if (prop) {
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0).normalize();
      const c = this.toScreen(pivot);
      const e = this.toScreen(pivot.clone().addScaledVector(right, prop.radius));
      const px = Math.hypot(e[0] - c[0], e[1] - c[1]);
      const r = this.host.canvas.getBoundingClientRect();
      Object.assign(this.circle.style, {
        left: `${r.left + c[0] - px}px`, top: `${r.top + c[1] - px}px`, width: `${2 * px}px`, height: `${2 * px}px`,
      });
      this.circle.hidden = false;
    } else {
      this.circle.hidden = true;
    }
    this.events.emit('renderRequested');
  }

  /** Keeps the header off the moved selection (its pivot) and the mouse. */
  private placeHeader(selection: [number, number]): void {
    const height = this.header.offsetHeight;
    const place = modalHeaderPlace([selection, this.mouse], this.host.canvas.getBoundingClientRect().height, height, HEADER_TOP, HEADER_BOTTOM);
    this.header.style.top = place === 'top' ? `${HEADER_TOP}px` : '';
    this.header.style.bottom = place === 'bottom' ? `${HEADER_BOTTOM}px` : '';
    // at the top it keeps clear of the axis widget; at the bottom nothing is beside it
    this.header.style.maxWidth = place === 'top' ? 'calc(100% - 240px)' : 'calc(100% - 24px)';
  }

  dispose(): void {
    for (const [t, type, f, o] of this.listeners) t.removeEventListener(type, f, o);
    this.header.remove();
    this.circle.remove();
  }
}
