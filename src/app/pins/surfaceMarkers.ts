import * as THREE from 'three';
import type { Lattice, Vec3 } from '../../core/index.js';
import { createDiscTexture } from '../../three/pointSprite.js';
import type { PinSet } from './pinSet.js';

const MAX_PINS = 256;

function markerPoints(capacity: number, color: number, size: number, texture: THREE.Texture): THREE.Points {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * capacity), 3));
  geometry.setDrawRange(0, 0);
  const material = new THREE.PointsMaterial({
    color, size, sizeAttenuation: false, map: texture, alphaTest: 0.5, depthTest: false, depthWrite: false, transparent: true,
  });
  const points = new THREE.Points(geometry, material);
  points.frustumCulled = false;
  points.visible = false; // shown once it has a point
  points.renderOrder = 1000; // on top of the model, like the control points
  return points;
}

/**
 * The surface tool's markers: the hovered surface point (yellow) and every pin (magenta) drawn at its
 * DEFORMED position (the rest point through the live lattice), on top of the model.
 */
export class SurfaceMarkers extends THREE.Group {
  private readonly texture = createDiscTexture();
  private readonly hoverPoint: THREE.Points;
  private readonly pinPoints: THREE.Points;
  /** Pins' deformed positions projected to canvas px (x, y per pin), refreshed by `screenPins`. */
  private pinWorld = new Float32Array(0);

  constructor() {
    super();
    this.name = 'surface markers';
    this.hoverPoint = markerPoints(1, 0xffd400, 12, this.texture);
    this.pinPoints = markerPoints(MAX_PINS, 0xff33cc, 12, this.texture);
    this.add(this.pinPoints, this.hoverPoint);
  }

  setHover(p: Vec3 | null): void {
    const g = this.hoverPoint.geometry;
    if (p) (g.getAttribute('position') as THREE.BufferAttribute).set(p).needsUpdate = true;
    g.setDrawRange(0, p ? 1 : 0);
    this.hoverPoint.visible = p !== null; // three.js would still issue an empty draw call each frame
  }

  get hoverVisible(): boolean {
    return this.hoverPoint.geometry.drawRange.count > 0;
  }

  /** Puts the pin markers where the lattice takes the pins now. */
  updatePins(pins: PinSet, lattice: Lattice): void {
    const n = Math.min(pins.count, MAX_PINS);
    this.pinPoints.visible = n > 0;
    // no pins (the usual case, every drag step): no buffer upload, no empty draw call
    if (n === 0 && this.pinWorld.length === 0) return;
    const attr = this.pinPoints.geometry.getAttribute('position') as THREE.BufferAttribute;
    const arr = attr.array as Float32Array;
    this.pinWorld = new Float32Array(3 * n);
    for (let i = 0; i < n; i++) {
      const d = lattice.evaluate(pins.get(i));
      arr.set(d, 3 * i);
      this.pinWorld.set(d, 3 * i);
    }
    attr.needsUpdate = true;
    this.pinPoints.geometry.setDrawRange(0, n);
  }

  /** Deformed pin positions (xyz per pin) as last drawn. */
  get pinPositions(): Float32Array {
    return this.pinWorld;
  }

  override dispose(): void {
    for (const p of [this.hoverPoint, this.pinPoints]) {
      p.geometry.dispose();
      (p.material as THREE.Material).dispose();
    }
    this.texture.dispose();
  }
}
