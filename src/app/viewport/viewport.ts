import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { projectPoints } from '../tools/project.js';

/** Width of the right-hand panel the view is offset for (so the panel never covers the model). */
export const PANEL_WIDTH = 260;

/** What the frame loop asks of the editor around each frame. */
export interface FrameHooks {
  /** Before a frame may render: bring pending edits into the scene (may request a render). */
  beforeFrame(): void;
  /** After a render: `ms` of CPU time in renderer.render, `now` the frame's timestamp. */
  rendered(ms: number, now: number): void;
}

/**
 * The canvas and what looks through it: renderer, scene with lights and grid, camera, orbit controls,
 * the on-demand frame loop, resize (the view is offset so the model centres left of the panel) and the
 * control points' screen positions for picking.
 */
export class Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  readonly grid: THREE.GridHelper;
  /** Main-thread ms of the last drawn frame (beforeFrame: edits into the scene; render: renderer.render), and frames drawn. */
  readonly timing = { beforeFrameMs: 0, renderMs: 0, frames: 0 };
  private orbit: OrbitControls | null = null;
  private readonly hooks: FrameHooks;
  private readonly window: Window;
  private readonly onResize = () => this.resize();
  private dirty = true;
  private running = false;
  private screenCache: Float32Array | null = null;
  private screenKey = '';

  constructor(container: HTMLElement, hooks: FrameHooks, win: Window = window) {
    this.hooks = hooks;
    this.window = win;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(win.devicePixelRatio || 1, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    const canvas = this.renderer.domElement;
    canvas.id = 'viewport';
    canvas.tabIndex = 0;
    container.appendChild(canvas);

    this.scene.background = new THREE.Color(0x3a3f47);
    const hemi = new THREE.HemisphereLight(0xf2f5ff, 0x3b3530, 1.6);
    const key = new THREE.DirectionalLight(0xffffff, 2.2);
    key.position.set(3, 5, 4);
    const rim = new THREE.DirectionalLight(0xbfd4ff, 0.6);
    rim.position.set(-4, 2, -3);
    this.scene.add(hemi, key, rim);
    this.grid = new THREE.GridHelper(10, 20, 0x555b66, 0x474c55);
    this.grid.name = 'grid';
    this.scene.add(this.grid);
    this.camera.position.set(3.5, 2.5, 4.5);
    win.addEventListener('resize', this.onResize);
    this.resize();
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.domElement;
  }

  /**
   * Adds the orbit controls. Call after the tools that listen on the canvas: their pointerdown runs
   * first, so they can switch orbiting off for presses they own.
   */
  addOrbitControls(): OrbitControls {
    if (this.orbit) return this.orbit;
    this.orbit = new OrbitControls(this.camera, this.canvas);
    this.orbit.enableDamping = false;
    this.orbit.addEventListener('change', () => this.requestRender());
    return this.orbit;
  }

  get controls(): OrbitControls {
    if (!this.orbit) throw new Error('Viewport.controls before addOrbitControls()');
    return this.orbit;
  }

  start(): void {
    if (this.running) return;
    this.running = true;
    const loop = (now: number) => {
      if (!this.running) return;
      const t0 = performance.now();
      this.hooks.beforeFrame();
      if (this.dirty) {
        this.dirty = false;
        const t1 = performance.now();
        this.renderer.render(this.scene, this.camera);
        const t2 = performance.now();
        this.timing.beforeFrameMs = t1 - t0;
        this.timing.renderMs = t2 - t1;
        this.timing.frames++;
        this.hooks.rendered(t2 - t1, now);
      }
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  requestRender(): void {
    this.dirty = true;
    this.screenKey = '';
  }

  /** Renders synchronously (used before flagging ready). */
  renderNow(): void {
    this.renderer.render(this.scene, this.camera);
    this.dirty = false;
  }

  resize(): void {
    const w = Math.max(1, this.window.innerWidth);
    const h = Math.max(1, this.window.innerHeight);
    this.renderer.setSize(w, h);
    const offset = w > 2.2 * PANEL_WIDTH ? PANEL_WIDTH : 0;
    this.camera.aspect = (w + offset) / h;
    // render the left part of a wider virtual view: the model centres in the space left of the panel
    if (offset) this.camera.setViewOffset(w + offset, h, offset, 0, w, h);
    else this.camera.clearViewOffset();
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** Fits near/far, the grid and (if `moveCamera`) the camera to the box around `points` (flat xyz). */
  frame(points: ArrayLike<number>, moveCamera: boolean): void {
    const box = new THREE.Box3();
    const v = new THREE.Vector3();
    for (let i = 0; i + 2 < points.length; i += 3) box.expandByPoint(v.set(points[i]!, points[i + 1]!, points[i + 2]!));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-6);
    if (moveCamera) {
      const dist = r / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 1.05;
      const dir = new THREE.Vector3(0.62, 0.45, 0.85).normalize();
      this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
      this.controls.target.copy(sphere.center);
    }
    this.camera.near = r / 100;
    this.camera.far = r * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.grid.position.set(sphere.center.x, box.min.y, sphere.center.z);
    this.grid.scale.setScalar(r / 2);
    this.requestRender();
  }

  /**
   * `points` (flat xyz) projected into canvas CSS px: x, y, visible per point. Cached until the camera,
   * the canvas size or `version` (the lattice's) changes.
   */
  screenPoints(points: ArrayLike<number>, version: number): Float32Array {
    const w = this.canvas.clientWidth || this.window.innerWidth;
    const h = this.canvas.clientHeight || this.window.innerHeight;
    const key = `${version}|${w}|${h}|${this.camera.matrixWorld.elements.join(',')}|${this.camera.projectionMatrix.elements[0]}`;
    if (this.screenCache && key === this.screenKey) return this.screenCache;
    this.screenCache = projectPoints(points, this.camera, w, h, this.screenCache ?? undefined);
    this.screenKey = key;
    return this.screenCache;
  }

  dispose(): void {
    this.running = false;
    this.window.removeEventListener('resize', this.onResize);
    this.orbit?.dispose();
    this.renderer.dispose();
    this.canvas.remove();
  }
}
