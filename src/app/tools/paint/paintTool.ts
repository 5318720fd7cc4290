import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { SurfacePicker } from '../surface/surfacePick.js';
import type { BrushSettings } from './brush.js';

/** What the brush's pointer and keys need. */
export interface PaintToolHost {
  readonly canvas: HTMLCanvasElement;
  readonly camera: THREE.Camera;
  readonly controls: OrbitControls;
  readonly brush: BrushSettings;
  /** Paint mode is on and a model is in. */
  active(): boolean;
  gizmoWantsPointer(): boolean;
  picker(): SurfacePicker | null;
  /** A stroke starts (false: none can, e.g. no weights yet). */
  begin(): boolean;
  /** One dab at `center` (root space) of `radius` (root units); `inverted`: Ctrl held. */
  dab(center: THREE.Vector3, radius: number, inverted: boolean): void;
  end(): void;
  /** F ended a resize: the radius changed (panel, autosave). */
  resized(): void;
}

/** Dabs along a fast pointer move: one every this fraction of the radius on screen (at most MAX_STEPS). */
const SPACING = 0.35;
const MAX_STEPS = 12;

/**
 * The weight brush's input: a left drag on the model paints (orbiting elsewhere, as with the surface
 * tool), Ctrl inverts while held, F resizes the brush by moving the mouse (Blender's: the ring's centre
 * stays, its rim follows the pointer; click or F again keeps it, Esc or right-click puts it back). The
 * ring follows the pointer. Registered before OrbitControls and before the editor's shortcuts.
 */
export class PaintTool {
  private readonly host: PaintToolHost;
  private readonly raycaster = new THREE.Raycaster();
  private readonly ring: HTMLDivElement;
  private painting = false;
  private last: { x: number; y: number } | null = null;
  private pointer: { x: number; y: number } | null = null;
  private resize: { cx: number; cy: number; before: number } | null = null;
  private readonly onDown = (e: PointerEvent) => this.down(e);
  private readonly onMove = (e: PointerEvent) => this.move(e);
  private readonly onUp = () => this.up();
  private readonly onKey = (e: KeyboardEvent) => this.key(e);

  constructor(host: PaintToolHost, ringParent: HTMLElement) {
    this.host = host;
    this.ring = document.createElement('div');
    this.ring.id = 'paint-brush';
    this.ring.style.cssText = 'position:absolute;pointer-events:none;border:1.5px solid rgba(255,255,255,0.85);'
      + 'box-shadow:0 0 0 1px rgba(0,0,0,0.35);border-radius:50%;display:none;z-index:5';
    ringParent.appendChild(this.ring);
    host.canvas.addEventListener('pointerdown', this.onDown);
    host.canvas.addEventListener('pointermove', this.onMove);
    window.addEventListener('pointerup', this.onUp);
    window.addEventListener('keydown', this.onKey, true);
  }

  get stroking(): boolean { return this.painting; }
  get resizing(): boolean { return this.resize !== null; }

  /** Paint mode went on or off: the ring shows at the pointer or hides; a stroke or resize ends. */
  refresh(): void {
    if (!this.host.active()) {
      if (this.painting) this.up();
      this.resize = null;
    }
    this.drawRing();
  }

  private local(e: { clientX: number; clientY: number }): { x: number; y: number } {
    const r = this.host.canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  private down(e: PointerEvent): void {
    if (!this.host.active()) return;
    if (this.resize) { this.endResize(e.button !== 0); e.stopImmediatePropagation(); return; }
    if (e.button !== 0 || e.altKey || this.host.gizmoWantsPointer()) return;
    const at = this.local(e);
    if (!this.hitAt(at)) return; // off the model: orbit as usual
    if (!this.host.begin()) return;
    this.host.controls.enabled = false;
    this.host.canvas.setPointerCapture?.(e.pointerId);
    this.painting = true;
    this.last = null;
    this.paintAt(at, e.ctrlKey || e.metaKey);
  }

  private move(e: PointerEvent): void {
    this.pointer = this.local(e);
    if (this.resize) {
      this.host.brush.radius = Math.round(Math.max(2, Math.min(500, Math.hypot(this.pointer.x - this.resize.cx, this.pointer.y - this.resize.cy))));
    } else if (this.painting) {
      const from = this.last!, to = this.pointer;
      const steps = Math.min(MAX_STEPS, Math.ceil(Math.hypot(to.x - from.x, to.y - from.y) / (SPACING * this.host.brush.radius)));
      for (let k = 1; k <= steps; k++) this.paintAt({ x: from.x + ((to.x - from.x) * k) / steps, y: from.y + ((to.y - from.y) * k) / steps }, e.ctrlKey || e.metaKey);
    }
    this.drawRing();
  }

  private up(): void {
    if (!this.painting) return;
    this.painting = false;
    this.host.controls.enabled = true;
    this.host.end();
  }

  private key(e: KeyboardEvent): void {
    if (!this.host.active() || e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT')) return;
    if (e.code === 'KeyF' && !this.painting) {
      // the paint mode's F is Blender's brush resize, not "frame selected"
      e.preventDefault();
      e.stopImmediatePropagation();
      if (this.resize) { this.endResize(false); return; }
      const p = this.pointer ?? { x: this.host.canvas.clientWidth / 2, y: this.host.canvas.clientHeight / 2 };
      this.resize = { cx: p.x - this.host.brush.radius, cy: p.y, before: this.host.brush.radius };
      this.drawRing();
    } else if ((e.key === 'Escape' || e.key === 'Enter') && this.resize) {
      e.stopImmediatePropagation();
      this.endResize(e.key === 'Escape');
    }
  }

  private endResize(cancel: boolean): void {
    const r = this.resize!;
    this.resize = null;
    if (cancel) this.host.brush.radius = r.before;
    this.drawRing();
    if (!cancel) this.host.resized();
  }

  private ray(at: { x: number; y: number }): THREE.Ray {
    const w = this.host.canvas.clientWidth, h = this.host.canvas.clientHeight;
    this.raycaster.setFromCamera(new THREE.Vector2((at.x / w) * 2 - 1, -(at.y / h) * 2 + 1), this.host.camera);
    return this.raycaster.ray;
  }

  private hitAt(at: { x: number; y: number }): THREE.Vector3 | null {
    const hit = this.host.picker()?.pick(this.ray(at));
    return hit ? new THREE.Vector3(...hit.deformed) : null;
  }

  private paintAt(at: { x: number; y: number }, inverted: boolean): void {
    this.last = at;
    const hit = this.hitAt(at);
    if (hit) this.host.dab(hit, this.worldRadius(hit), inverted);
  }

  /** The brush's screen radius in root units at the depth of `p` (perspective or orthographic). */
  private worldRadius(p: THREE.Vector3): number {
    const ndc = p.clone().project(this.host.camera);
    const rim = new THREE.Vector3(ndc.x + (2 * this.host.brush.radius) / this.host.canvas.clientWidth, ndc.y, ndc.z).unproject(this.host.camera);
    return rim.distanceTo(p);
  }

  private drawRing(): void {
    const s = this.ring.style;
    const centre = this.resize ? { x: this.resize.cx, y: this.resize.cy } : this.pointer;
    if (!this.host.active() || !centre) { s.display = 'none'; return; }
    const r = this.host.brush.radius;
    const c = this.host.canvas;
    s.display = 'block';
    s.left = `${c.offsetLeft + centre.x - r}px`;
    s.top = `${c.offsetTop + centre.y - r}px`;
    s.width = s.height = `${2 * r}px`;
  }

  dispose(): void {
    this.host.canvas.removeEventListener('pointerdown', this.onDown);
    this.host.canvas.removeEventListener('pointermove', this.onMove);
    window.removeEventListener('pointerup', this.onUp);
    window.removeEventListener('keydown', this.onKey, true);
    this.ring.remove();
  }
}
