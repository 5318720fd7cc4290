import * as THREE from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { Vec3 } from '../../../core/index.js';
import type { ModelTriangles } from '../../volume/modelTriangles.js';

/** A point on the deformed surface and the rest-space point it comes from. */
export interface SurfaceHit {
  /** Where the ray meets the deformed surface (root space = world: the model root has no transform). */
  deformed: Vec3;
  /** The same surface point in rest space: the hit triangle's barycentric coordinates on the rest geometry. */
  rest: Vec3;
}

/**
 * Ray picking on the CPU copy of the deformed mesh through a three-mesh-bvh BVH. The BVH is built once per
 * model and refitted (not rebuilt) after an edit: `stale()` marks it, the next `pick` copies the deformed
 * positions in and refits, so a hover after a drag costs one refit and every other hover a BVH query.
 */
export class SurfacePicker {
  private readonly geometry = new THREE.BufferGeometry();
  private readonly bvh: MeshBVH;
  private readonly positions: THREE.BufferAttribute;
  private readonly rest: Float32Array;
  private dirty = true;
  private readonly tri = new THREE.Triangle();
  private readonly bary = new THREE.Vector3();
  private readonly sphere = new THREE.Sphere();
  /** verticesNear: the query each vertex was last seen by (so a vertex of six triangles is visited once). */
  private stamp: Uint32Array | null = null;
  private mark = 0;

  /**
   * `deformed()` reads the deformed positions (root space, same vertex order as `mesh.rest`); `shown(v)`,
   * given, says whether vertex v's object is shown now: a pick goes through the triangles of hidden ones.
   */
  constructor(mesh: ModelTriangles, private readonly deformed: () => Float32Array, private readonly shown?: (vertex: number) => boolean) {
    this.rest = mesh.rest;
    this.positions = new THREE.BufferAttribute(new Float32Array(mesh.rest), 3);
    this.geometry.setAttribute('position', this.positions);
    // the BVH reorders the triangles of the index it is given: hand it its own copy
    this.geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(mesh.index), 1));
    this.refresh();
    this.bvh = new MeshBVH(this.geometry);
  }

  /** The deformed surface changed (an edit ended, undo, a rebind): refit before the next pick. */
  stale(): void {
    this.dirty = true;
  }

  private refresh(): boolean {
    if (!this.dirty) return false;
    this.dirty = false;
    const d = this.deformed();
    if (d.length === this.positions.array.length) (this.positions.array as Float32Array).set(d);
    return true;
  }

  /** The first hit of `ray` (world space) on the deformed surface, either side, or null. */
  pick(ray: THREE.Ray): SurfaceHit | null {
    if (this.refresh()) this.bvh.refit();
    const hit = this.firstShown(ray);
    if (!hit || !hit.face) return null;
    const { a, b, c } = hit.face;
    const p = this.positions.array as Float32Array;
    this.tri.a.fromArray(p, 3 * a);
    this.tri.b.fromArray(p, 3 * b);
    this.tri.c.fromArray(p, 3 * c);
    if (!this.tri.getBarycoord(hit.point, this.bary)) return null; // degenerate triangle
    const { x: u, y: v, z: w } = this.bary;
    const r = this.rest;
    const rest: Vec3 = [0, 0, 0];
    for (let k = 0; k < 3; k++) rest[k] = u * r[3 * a + k]! + v * r[3 * b + k]! + w * r[3 * c + k]!;
    return { deformed: [hit.point.x, hit.point.y, hit.point.z], rest };
  }

  /** The nearest hit on a shown object's triangle (every hit when something may be hidden, else the BVH's first). */
  private firstShown(ray: THREE.Ray): THREE.Intersection | null {
    const shown = this.shown;
    if (!shown) return this.bvh.raycastFirst(ray, THREE.DoubleSide);
    let best: THREE.Intersection | null = null;
    for (const hit of this.bvh.raycast(ray, THREE.DoubleSide)) {
      if (hit.face && shown(hit.face.a) && (!best || hit.distance < best.distance)) best = hit;
    }
    return best;
  }

  /**
   * Every vertex of the deformed surface within `radius` of `center` (root space), once each, with its
   * distance: a shapecast down the BVH (the weight brush's query; the cost follows what the sphere covers,
   * not the model). Vertices of hidden objects are left out: the brush paints only what is shown.
   */
  verticesNear(center: THREE.Vector3, radius: number, visit: (vertex: number, distance: number) => void): void {
    if (this.refresh()) this.bvh.refit();
    const p = this.positions.array as Float32Array;
    const index = this.geometry.index!.array as Uint32Array;
    const stamp = (this.stamp ??= new Uint32Array(this.positions.count));
    if (this.mark === 0xffffffff) { stamp.fill(0); this.mark = 0; }
    const mark = ++this.mark;
    this.sphere.set(center, radius);
    const r2 = radius * radius, cx = center.x, cy = center.y, cz = center.z, shown = this.shown;
    this.bvh.shapecast({
      intersectsBounds: (box) => this.sphere.intersectsBox(box),
      intersectsRange: (offset, count) => {
        for (let e = 3 * offset; e < 3 * (offset + count); e++) {
          const v = index[e]!;
          if (stamp[v] === mark) continue;
          stamp[v] = mark;
          if (shown && !shown(v)) continue;
          const dx = p[3 * v]! - cx, dy = p[3 * v + 1]! - cy, dz = p[3 * v + 2]! - cz;
          const d2 = dx * dx + dy * dy + dz * dz;
          if (d2 <= r2) visit(v, Math.sqrt(d2));
        }
        return false;
      },
    });
  }

  dispose(): void {
    this.geometry.dispose();
  }
}
