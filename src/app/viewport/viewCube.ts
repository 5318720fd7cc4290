import * as THREE from 'three';
import type { ViewName } from './views.js';

/** What clicking the axis widget does. */
export interface ViewCubeHost {
  viewFrom(view: ViewName): void;
  toggleOrthographic(): void;
}

const SIZE = 96; // CSS px
const BUBBLE = 9;
/** The rotation part of a column-major Matrix4. */
const ROTATION = [0, 1, 2, 4, 5, 6, 8, 9, 10];
const AXES: { view: ViewName; dir: [number, number, number]; color: string; label: string }[] = [
  { view: 'right', dir: [1, 0, 0], color: '#e5484d', label: 'X' },
  { view: 'top', dir: [0, 1, 0], color: '#46a758', label: 'Y' },
  { view: 'front', dir: [0, 0, 1], color: '#3e7bfa', label: 'Z' },
  { view: 'left', dir: [-1, 0, 0], color: '#8c3a3d', label: '' },
  { view: 'bottom', dir: [0, -1, 0], color: '#35663f', label: '' },
  { view: 'back', dir: [0, 0, -1], color: '#2f4d8a', label: '' },
];

/**
 * A Blender-style axis widget in the canvas's top-right corner, left of the panel: the world axes as
 * the camera sees them; click a bubble to look along it (X: right view, Y: top, Z: front; the dark ones
 * the opposite side), click the middle to toggle orthographic. Drawn on a 2D canvas after each render.
 */
export class ViewCube {
  readonly element: HTMLCanvasElement;
  private readonly host: ViewCubeHost;
  private readonly projected: { x: number; y: number; depth: number }[] = AXES.map(() => ({ x: 0, y: 0, depth: 0 }));
  private ortho = false;
  /** The camera rotation (matrixWorld's 3×3 entries, by index) last drawn; empty before the first draw. */
  private readonly drawnFor: number[] = [];
  private readonly inverse = new THREE.Matrix4();
  private readonly scratch = new THREE.Vector3();

  constructor(parent: HTMLElement, host: ViewCubeHost) {
    this.host = host;
    const el = document.createElement('canvas');
    el.id = 'view-cube';
    el.title = 'Click an axis to look along it; the middle toggles orthographic';
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    el.width = SIZE * dpr;
    el.height = SIZE * dpr;
    Object.assign(el.style, {
      position: 'absolute', top: '8px', right: '8px', width: `${SIZE}px`, height: `${SIZE}px`,
      zIndex: '4', cursor: 'pointer', borderRadius: '50%', background: 'rgba(255,255,255,0.06)',
    });
    el.addEventListener('click', (e) => this.click(e));
    parent.appendChild(el);
    this.element = el;
  }

  /**
   * Redraws for `camera`'s orientation. Called after every render; it draws only when the camera turned
   * or the projection switched (a drag renders every step with the camera still).
   */
  update(camera: THREE.Camera, orthographic: boolean): void {
    const e = camera.matrixWorld.elements;
    const drawn = this.drawnFor;
    let same = orthographic === this.ortho && drawn[0] !== undefined;
    for (const i of ROTATION) if (drawn[i] !== e[i]) { same = false; drawn[i] = e[i]!; }
    if (same) return;
    this.ortho = orthographic;
    const inv = this.inverse.extractRotation(camera.matrixWorld).invert();
    const v = this.scratch;
    const r = SIZE / 2 - BUBBLE - 2;
    AXES.forEach((a, i) => {
      v.set(...a.dir).applyMatrix4(inv);
      this.projected[i] = { x: SIZE / 2 + v.x * r, y: SIZE / 2 - v.y * r, depth: v.z };
    });
    this.draw();
  }

  private draw(): void {
    const ctx = this.element.getContext('2d');
    if (!ctx) return;
    const dpr = this.element.width / SIZE;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, SIZE, SIZE);
    const order = AXES.map((_, i) => i).sort((a, b) => this.projected[a]!.depth - this.projected[b]!.depth);
    for (const i of order) {
      const a = AXES[i]!, p = this.projected[i]!;
      if (a.label) {
        ctx.strokeStyle = a.color;
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.moveTo(SIZE / 2, SIZE / 2);
        ctx.lineTo(p.x, p.y);
        ctx.stroke();
      }
      ctx.fillStyle = a.color;
      ctx.beginPath();
      ctx.arc(p.x, p.y, a.label ? BUBBLE : BUBBLE - 2, 0, 2 * Math.PI);
      ctx.fill();
      if (a.label) {
        ctx.fillStyle = '#fff';
        ctx.font = 'bold 11px system-ui, sans-serif';
        ctx.textAlign = 'center';
        ctx.textBaseline = 'middle';
        ctx.fillText(a.label, p.x, p.y + 0.5);
      }
    }
    ctx.fillStyle = 'rgba(230,235,242,0.85)';
    ctx.font = '9px system-ui, sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText(this.ortho ? 'ortho' : 'persp', SIZE / 2, SIZE - 6);
  }

  /** The axis bubble at widget px (x, y), front-most first; null for the middle/none. */
  hit(x: number, y: number): ViewName | null {
    let best: ViewName | null = null, bestDepth = -Infinity;
    AXES.forEach((a, i) => {
      const p = this.projected[i]!;
      if (Math.hypot(p.x - x, p.y - y) <= BUBBLE + 1 && p.depth > bestDepth) { best = a.view; bestDepth = p.depth; }
    });
    return best;
  }

  private click(e: MouseEvent): void {
    const r = this.element.getBoundingClientRect();
    const x = e.clientX - r.left, y = e.clientY - r.top;
    const view = this.hit(x, y);
    if (view) this.host.viewFrom(view);
    else if (Math.hypot(x - SIZE / 2, y - SIZE / 2) < SIZE / 2) this.host.toggleOrthographic();
  }

  dispose(): void {
    this.element.remove();
  }
}
