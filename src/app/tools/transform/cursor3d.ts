import * as THREE from 'three';
import type { Vec3 } from '../../../core/index.js';
import { nearestPoint } from '../../shared/selection.js';
import { PICK_TOLERANCE } from '../pointer/pointerTool.js';

/** What placing the 3D cursor needs from the editor. */
export interface CursorHost {
  readonly canvas: HTMLCanvasElement;
  camera(): THREE.Camera;
  /** Control points in canvas CSS px (x, y, visible per point). */
  screenPoints(): Float32Array;
  pointWorld(index: number): Vec3;
  /** What a click can land on (the model); null before a model is in. */
  surface(): THREE.Object3D | null;
  /** Where the cursor goes when the click hits nothing: a point on the view plane through here. */
  fallbackDepth(): Vec3;
  placed(point: Vec3, on: string): void;
}

/**
 * Blender's 3D cursor: Shift+right-click puts it on a control point (within the pick tolerance), else on
 * the model's surface, else on the view plane through the orbit target. The "3D cursor" pivot uses it.
 * Drawn as a red-white ring with a cross, on top of everything, a constant size on screen.
 */
export class Cursor3D {
  readonly object = new THREE.Group();
  private readonly host: CursorHost;
  private readonly raycaster = new THREE.Raycaster();
  private readonly onDown: (e: PointerEvent) => void;
  private readonly onContext: (e: Event) => void;
  private swallowMenu = false;

  constructor(host: CursorHost, scene: THREE.Scene) {
    this.host = host;
    this.object.name = '3D cursor';
    // one draw call: the ring in 16 red and white dashes (Blender's cursor) and the dark cross, as segments
    const points: number[] = [];
    const colours: number[] = [];
    const segment = (a: number[], b: number[], colour: number) => {
      points.push(...a, ...b);
      const c = new THREE.Color(colour);
      colours.push(c.r, c.g, c.b, c.r, c.g, c.b);
    };
    const SIDES = 32;
    for (let i = 0; i < SIDES; i++) {
      const a0 = (i / SIDES) * 2 * Math.PI, a1 = ((i + 1) / SIDES) * 2 * Math.PI;
      segment([Math.cos(a0), Math.sin(a0), 0], [Math.cos(a1), Math.sin(a1), 0], Math.floor(i / 2) % 2 === 0 ? 0xff3333 : 0xffffff);
    }
    for (const [a, b] of [[-1.6, -0.5], [0.5, 1.6]]) {
      segment([a!, 0, 0], [b!, 0, 0], 0x222222);
      segment([0, a!, 0], [0, b!, 0], 0x222222);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true }));
    lines.renderOrder = 1003;
    lines.frustumCulled = false;
    this.object.add(lines);
    // constant screen size: scale with the distance to the camera before each render
    lines.onBeforeRender = (_r, _s, camera) => this.fitToScreen(camera);
    scene.add(this.object);
    this.onDown = (e) => this.down(e);
    this.onContext = (e) => { if (this.swallowMenu) { e.preventDefault(); this.swallowMenu = false; } };
    // capture phase: before the orbit controls' pan on right-drag
    window.addEventListener('pointerdown', this.onDown, { capture: true });
    window.addEventListener('contextmenu', this.onContext, { capture: true });
  }

  get position(): Vec3 {
    return [this.object.position.x, this.object.position.y, this.object.position.z];
  }

  set(p: Vec3): void {
    this.object.position.set(p[0], p[1], p[2]);
    this.object.updateMatrixWorld(true);
  }

  private fitToScreen(camera: THREE.Camera): void {
    const d = camera.position.distanceTo(this.object.position);
    const s = (camera as THREE.OrthographicCamera).isOrthographicCamera
      ? 12 / ((camera as THREE.OrthographicCamera).zoom * 400)
      : d * 0.012;
    this.object.scale.setScalar(s);
    this.object.quaternion.copy(camera.quaternion);
    this.object.updateMatrixWorld(true);
  }

  private down(e: PointerEvent): void {
    if (e.button !== 2 || !e.shiftKey || e.target !== this.host.canvas) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    this.swallowMenu = true;
    const r = this.host.canvas.getBoundingClientRect();
    const x = e.clientX - r.left, y = e.clientY - r.top;
    this.placeAt(x, y);
  }

  /** Places the cursor for a Shift+right-click at canvas px (x, y). */
  placeAt(x: number, y: number): void {
    const h = this.host;
    const picked = nearestPoint(h.screenPoints(), x, y, PICK_TOLERANCE);
    if (picked >= 0) {
      this.set(h.pointWorld(picked));
      h.placed(this.position, `control point ${picked}`);
      return;
    }
    const r = h.canvas.getBoundingClientRect();
    this.raycaster.setFromCamera(new THREE.Vector2((x / r.width) * 2 - 1, -(y / r.height) * 2 + 1), h.camera());
    const surface = h.surface();
    const hit = surface ? this.raycaster.intersectObject(surface, true).find((i) => (i.object as THREE.Mesh).isMesh) : undefined;
    if (hit) {
      this.set([hit.point.x, hit.point.y, hit.point.z]);
      h.placed(this.position, 'the model');
      return;
    }
    const n = new THREE.Vector3();
    h.camera().getWorldDirection(n);
    const plane = new THREE.Plane().setFromNormalAndCoplanarPoint(n, new THREE.Vector3(...h.fallbackDepth()));
    const p = this.raycaster.ray.intersectPlane(plane, new THREE.Vector3());
    if (p) {
      this.set([p.x, p.y, p.z]);
      h.placed(this.position, 'the view plane');
    }
  }

  dispose(): void {
    window.removeEventListener('pointerdown', this.onDown, { capture: true });
    window.removeEventListener('contextmenu', this.onContext, { capture: true });
    this.object.removeFromParent();
    this.object.traverse((o) => {
      const m = o as THREE.Line;
      if (m.geometry) m.geometry.dispose();
      if (m.material) (m.material as THREE.Material).dispose();
    });
  }
}
