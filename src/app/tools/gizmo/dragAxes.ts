import * as THREE from 'three';

/** The gizmo's axis colours (TransformControls' handles): x red, y green, z blue. */
const AXIS_COLOURS: Record<'X' | 'Y' | 'Z', THREE.Color> = { X: new THREE.Color(0xff0000), Y: new THREE.Color(0x00ff00), Z: new THREE.Color(0x0000ff) };
const UNIT: Record<'X' | 'Y' | 'Z', THREE.Vector3> = { X: new THREE.Vector3(1, 0, 0), Y: new THREE.Vector3(0, 1, 0), Z: new THREE.Vector3(0, 0, 1) };

/** The single axes a gizmo handle constrains to: 'Y' → Y, 'XY' → X and Y; free handles ('XYZ', 'E', 'XYZE') none. */
export function constrainedAxes(axis: string | null): Array<'X' | 'Y' | 'Z'> {
  if (axis === null || axis === 'E' || axis.startsWith('XYZ')) return [];
  return (['X', 'Y', 'Z'] as const).filter((a) => axis.includes(a));
}

/**
 * What a gizmo drag shows instead of the gizmo (Blender hides its gizmo while transforming and draws the
 * constraint axes): a line through the drag's start along each constrained axis, in the axis's colour,
 * over everything. One draw call, and nothing to update per step: the dragged point moves along these
 * lines (or within their plane), and they were placed when the drag began.
 */
export class DragAxes extends THREE.LineSegments<THREE.BufferGeometry, THREE.LineBasicMaterial> {
  private readonly positions = new Float32Array(18);
  private readonly colours = new Float32Array(18);
  private shown = '';

  constructor() {
    super(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true, opacity: 0.75 }));
    this.name = 'drag axes';
    this.geometry.setAttribute('position', new THREE.BufferAttribute(this.positions, 3));
    this.geometry.setAttribute('color', new THREE.BufferAttribute(this.colours, 3));
    this.visible = false;
    this.frustumCulled = false;
    this.matrixAutoUpdate = false; // the lines are written in world space
    this.renderOrder = 999;
  }

  /** The axes shown now ('' when hidden): 'Y', 'XY', … */
  get axes(): string {
    return this.visible ? this.shown : '';
  }

  /**
   * Shows `axis`'s constraint lines through `origin`, turned by `orientation` (the gizmo's axes at the
   * drag's start), across the whole view of `camera`: to its far distance each way, but never behind its
   * near plane (SwiftShader drops a line that crosses it rather than clipping it).
   */
  show(axis: string | null, origin: THREE.Vector3, orientation: THREE.Quaternion, camera: THREE.PerspectiveCamera | THREE.OrthographicCamera): void {
    const axes = constrainedAxes(axis);
    const view = camera.getWorldDirection(new THREE.Vector3());
    const depth = origin.clone().sub(camera.getWorldPosition(new THREE.Vector3())).dot(view);
    const d = new THREE.Vector3();
    axes.forEach((a, n) => {
      d.copy(UNIT[a]).applyQuaternion(orientation);
      const toward = Math.abs(d.dot(view)); // depth gained per unit along the axis
      const length = toward > 1e-9 ? Math.min(camera.far, (0.99 * (depth - camera.near)) / toward) : camera.far;
      d.multiplyScalar(Math.max(length, 0));
      origin.clone().sub(d).toArray(this.positions, 6 * n);
      origin.clone().add(d).toArray(this.positions, 6 * n + 3);
      AXIS_COLOURS[a].toArray(this.colours, 6 * n);
      AXIS_COLOURS[a].toArray(this.colours, 6 * n + 3);
    });
    this.geometry.setDrawRange(0, 2 * axes.length);
    this.geometry.getAttribute('position').needsUpdate = true;
    this.geometry.getAttribute('color').needsUpdate = true;
    this.shown = axes.join('');
    this.visible = axes.length > 0;
  }

  hide(): void {
    this.visible = false;
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
