import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { projectPoints } from './project.js';
import { orthoHalfHeight } from './views.js';

/** Where the camera looks from and how it projects: what a reload puts back. */
export interface CameraState {
  projection: 'perspective' | 'orthographic';
  position: [number, number, number];
  target: [number, number, number];
  up: [number, number, number];
  zoom: number;
}

/** The model's extent the floor grid goes under (its lowest point, its centre and size in x/z). */
export interface GridPlacement {
  minY: number;
  centerX: number;
  centerZ: number;
  radius: number;
}

/** What the frame loop asks of the editor around each frame. */
export interface FrameHooks {
  /** Before a frame may render: bring pending edits into the scene (may request a render). */
  beforeFrame(): void;
  /** After a render: `ms` of CPU time in renderer.render, `now` the frame's timestamp. */
  rendered(ms: number, now: number): void;
}

/** Where the grid goes under a shape with these bounds ([minX, minY, minZ, maxX, maxY, maxZ]): its lowest y, centred in x/z. */
export function gridUnder(bounds: ArrayLike<number>): GridPlacement {
  const [minX, minY, minZ, maxX, maxY, maxZ] = [bounds[0]!, bounds[1]!, bounds[2]!, bounds[3]!, bounds[4]!, bounds[5]!];
  return { minY, centerX: (minX + maxX) / 2, centerZ: (minZ + maxZ) / 2, radius: 0.5 * Math.hypot(maxX - minX, maxY - minY, maxZ - minZ) };
}

/**
 * The canvas and what looks through it: renderer, scene with lights and grid, camera, orbit controls,
 * the on-demand frame loop, resize (to its container: the panel and toolbar sit beside the canvas, never
 * over it) and the control points' screen positions for picking.
 */
export class Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly perspective = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  /** Used instead of `perspective` while the orthographic view (numpad 5) is on. */
  readonly orthographic = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 1000);
  /** The camera the view renders through now (tools read it on every use). */
  camera: THREE.PerspectiveCamera | THREE.OrthographicCamera = this.perspective;
  /** Called after switching between perspective and orthographic (the gizmo holds a camera). */
  onCameraSwitch: (camera: THREE.Camera) => void = () => {};
  readonly grid: THREE.GridHelper;
  /**
   * Main-thread ms of the last drawn frame (beforeFrame: edits into the scene; render: renderer.render),
   * its draw calls, and frames drawn.
   */
  readonly timing = { beforeFrameMs: 0, renderMs: 0, drawCalls: 0, frames: 0 };
  private orbit: OrbitControls | null = null;
  private readonly hooks: FrameHooks;
  private readonly window: Window;
  private readonly onResize = () => this.resize();
  private readonly container: HTMLElement;
  private readonly observer: ResizeObserver | null;
  private dirty = true;
  private running = false;
  private screenCache: Float32Array | null = null;
  private screenKey = '';

  constructor(container: HTMLElement, hooks: FrameHooks, win: Window = window) {
    this.hooks = hooks;
    this.window = win;
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(win.devicePixelRatio || 1, 2));
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    // three.js reads these three (gl.getParameter, a synchronous round trip to the GPU process) before
    // its first texture sub-upload unless its state cache holds them: the first drag step of the GPU
    // backend stalled ~50 ms on a busy SwiftShader. Setting the GL defaults through the cache avoids it.
    const gl = this.renderer.getContext();
    if (typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext) {
      for (const name of [gl.UNPACK_ROW_LENGTH, gl.UNPACK_SKIP_PIXELS, gl.UNPACK_SKIP_ROWS]) this.renderer.state.pixelStorei(name, 0);
    }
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
    // static: their matrices are composed when they are placed, not every frame (placeGrid, frame)
    for (const o of [hemi, key, rim, this.grid]) {
      o.updateMatrix();
      o.matrixAutoUpdate = false;
    }
    this.camera.position.set(3.5, 2.5, 4.5);
    win.addEventListener('resize', this.onResize);
    // the toolbar wraps on narrow windows: the canvas area changes without a window resize
    this.observer = typeof ResizeObserver === 'function' ? new ResizeObserver(this.onResize) : null;
    this.observer?.observe(container);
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
        this.timing.drawCalls = this.renderer.info.render.calls;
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
    const w = Math.max(1, this.container.clientWidth || this.window.innerWidth);
    const h = Math.max(1, this.container.clientHeight || this.window.innerHeight);
    const size = this.renderer.getSize(new THREE.Vector2());
    if (size.x !== w || size.y !== h) this.renderer.setSize(w, h);
    // the canvas has its own column beside the panel: no view offset needed
    this.perspective.aspect = w / h;
    this.fitOrtho(w / h);
    for (const c of [this.perspective, this.orthographic]) {
      c.clearViewOffset();
      c.updateProjectionMatrix();
    }
    this.requestRender();
  }

  /** The camera as a reload should put it back. */
  cameraState(): CameraState {
    const c = this.camera;
    const t = this.orbit?.target ?? new THREE.Vector3();
    return {
      projection: 'perspective',
      position: [c.position.x, c.position.y, c.position.z],
      target: [t.x, t.y, t.z],
      up: [c.up.x, c.up.y, c.up.z],
      zoom: c.zoom,
    };
  }

  /** Puts a saved camera back (ignored when its numbers are not finite). */
  setCameraState(s: CameraState): void {
    const finite = [...s.position, ...s.target, ...s.up, s.zoom].every(Number.isFinite);
    if (!finite || s.zoom <= 0) return;
    this.camera.position.set(...s.position);
    this.camera.up.set(...s.up);
    this.camera.zoom = s.zoom;
    this.orbit?.target.set(...s.target);
    this.camera.updateProjectionMatrix();
    this.orbit?.update();
    this.requestRender();
  }

  /** Lays the floor grid under the model's lowest point (not the lattice's bottom face). */
  placeGrid(p: GridPlacement): void {
    this.grid.position.set(p.centerX, p.minY, p.centerZ);
    this.grid.scale.setScalar(Math.max(p.radius, 1e-6) / 2);
    this.grid.updateMatrix();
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
      const dist = r / Math.sin(THREE.MathUtils.degToRad(this.perspective.fov / 2)) * 1.05;
      const dir = new THREE.Vector3(0.62, 0.45, 0.85).normalize();
      this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
      this.controls.target.copy(sphere.center);
    }
    for (const c of [this.perspective, this.orthographic]) {
      c.near = r / 100;
      c.far = r * 100;
    }
    if (this.camera === this.orthographic) { this.orthographic.zoom = 1; this.fitOrtho(this.perspective.aspect); }
    this.camera.updateProjectionMatrix();
    this.controls.update();
    // the editor then puts the grid under the model (placeGrid); this is the fallback without one
    this.grid.position.set(sphere.center.x, box.min.y, sphere.center.z);
    this.grid.scale.setScalar(r / 2);
    this.grid.updateMatrix();
    this.requestRender();
  }

  get isOrthographic(): boolean {
    return this.camera === this.orthographic;
  }

  /**
   * Switches between the perspective and an orthographic camera of the same pose and on-screen scale at
   * the orbit target (numpad 5). The orbit controls and `onCameraSwitch` get the new camera.
   */
  setOrthographic(on: boolean): void {
    if (on === this.isOrthographic) return;
    const from = this.camera;
    const to = on ? this.orthographic : this.perspective;
    to.position.copy(from.position);
    to.quaternion.copy(from.quaternion);
    to.up.copy(from.up);
    if (on) {
      this.orthographic.zoom = 1;
      this.fitOrtho(this.perspective.aspect);
    } else {
      // keep the picture's scale: move the camera to the distance the ortho zoom showed
      const target = this.controls.target;
      const d = from.position.distanceTo(target) / this.orthographic.zoom;
      const dir = new THREE.Vector3().subVectors(from.position, target).normalize();
      to.position.copy(target).addScaledVector(dir, d);
    }
    to.updateProjectionMatrix();
    to.updateMatrixWorld();
    this.camera = to;
    if (this.orbit) {
      this.orbit.object = to;
      this.orbit.update();
    }
    this.onCameraSwitch(to);
    this.requestRender();
  }

  /** Sizes the orthographic frustum to what the perspective camera shows at the orbit target. */
  private fitOrtho(aspect: number): void {
    const d = this.orbit ? this.camera.position.distanceTo(this.orbit.target) : this.camera.position.length();
    const hh = orthoHalfHeight(this.perspective.fov, d);
    Object.assign(this.orthographic, { left: -hh * aspect, right: hh * aspect, top: hh, bottom: -hh });
    this.orthographic.updateProjectionMatrix();
  }

  /**
   * `points` (flat xyz) projected into canvas CSS px: x, y, visible per point. Cached until the camera,
   * the canvas size or `version` (the lattice's) changes.
   */
  screenPoints(points: ArrayLike<number>, version: number): Float32Array {
    const w = this.canvas.clientWidth || this.window.innerWidth;
    const h = this.canvas.clientHeight || this.window.innerHeight;
    const key = `${version}|${w}|${h}|${this.camera.matrixWorld.elements.join(',')}|${this.camera.projectionMatrix.elements[0]}|${this.camera.projectionMatrix.elements[15]}`;
    if (this.screenCache && key === this.screenKey) return this.screenCache;
    this.screenCache = projectPoints(points, this.camera, w, h, this.screenCache ?? undefined);
    this.screenKey = key;
    return this.screenCache;
  }

  dispose(): void {
    this.running = false;
    this.window.removeEventListener('resize', this.onResize);
    this.observer?.disconnect();
    this.orbit?.dispose();
    this.renderer.dispose();
    this.canvas.remove();
  }
}
