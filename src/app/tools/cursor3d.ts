import * as THREE from 'three';
import type { Vec3 } from '../../core/index.js';
import { nearestPoint } from '../selection.js';
import { PICK_TOLERANCE } from './pointerTool.js';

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
    const ringPts: THREE.Vector3[] = [];
    for (let i = 0; i <= 32; i++) ringPts.push(new THREE.Vector3(Math.cos((i / 32) * 2 * Math.PI), Math.sin((i / 32) * 2 * Math.PI), 0));
    const ring = new THREE.Line(new THREE.BufferGeometry().setFromPoints(ringPts),
      new THREE.LineDashedMaterial({ color: 0xff3333, dashSize: 0.4, gapSize: 0.4, depthTest: false, transparent: true }));
    ring.computeLineDistances();
    const cross = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints([
      new THREE.Vector3(-1.6, 0, 0), new THREE.Vector3(-0.5, 0, 0), new THREE.Vector3(0.5, 0, 0), new THREE.Vector3(1.6, 0, 0),
      new THREE.Vector3(0, -1.6, 0), new THREE.Vector3(0, -0.5, 0), new THREE.Vector3(0, 0.5, 0), new THREE.Vector3(0, 1.6, 0),
    ]), new THREE.LineBasicMaterial({ color: 0x222222, depthTest: false, transparent: true }));
    for (const o of [ring, cross]) { o.renderOrder = 1003; o.frustumCulled = false; }
    this.object.add(ring, cross);
    // constant screen size: scale with the distance to the camera before each render
    ring.onBeforeRender = (_r, _s, camera) => this.fitToScreen(camera);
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
