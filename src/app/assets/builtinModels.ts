import * as THREE from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import { cells as bunnyCells, positions as bunnyPositions } from 'bunny';

/** The models the editor offers without a file. */
export type BuiltinModelName = 'teapot' | 'bunny' | 'torus-knot' | 'sphere' | 'box' | 'cylinder';

export const BUILTIN_MODELS: readonly BuiltinModelName[] = Object.freeze([
  'teapot', 'bunny', 'torus-knot', 'sphere', 'box', 'cylinder',
]);

export interface BuiltinModelOptions {
  /** 'sphere': approximate vertex count; others: a tessellation hint (segments), ignored by 'bunny'. */
  detail?: number;
}

/** Largest extent of every built-in model, in world units. */
export const MODEL_SIZE = 2;

const COLOURS = {
  teapotBody: 0xd9a066,
  teapotLid: 0x6fa8dc,
  bunny: 0xe8d8c8,
  torusKnot: 0xc0504d,
  sphere: 0x7fbf7f,
  box: 0x8e7cc3,
  cylinder: 0xf1c232,
} as const;

interface Part { name: string; geometry: THREE.BufferGeometry; colour: number }

/**
 * A fresh Group of one or more meshes, centred at the origin with its largest extent ~2 units.
 * Centring and scaling are baked into the geometry so every mesh has an identity transform.
 */
export function createBuiltinModel(name: BuiltinModelName, options: BuiltinModelOptions = {}): THREE.Group {
  const parts = buildParts(name, options.detail);
  normaliseParts(parts.map((p) => p.geometry));
  const group = new THREE.Group();
  group.name = name;
  for (const part of parts) {
    if (!part.geometry.getAttribute('normal')) part.geometry.computeVertexNormals();
    part.geometry.computeBoundingBox();
    part.geometry.computeBoundingSphere();
    const material = new THREE.MeshStandardMaterial({ color: part.colour, roughness: 0.55, metalness: 0.1 });
    const mesh = new THREE.Mesh(part.geometry, material);
    mesh.name = part.name;
    group.add(mesh);
  }
  return group;
}

function buildParts(name: BuiltinModelName, detail: number | undefined): Part[] {
  switch (name) {
    case 'teapot': {
      const segments = segmentsHint(detail, 10, 2, 64);
      // Body (with bottom) and lid as separate meshes: a multi-mesh model out of the box.
      const body = new TeapotGeometry(1, segments, true, false, true, true, false);
      const lid = new TeapotGeometry(1, segments, false, true, false, true, false);
      return [
        { name: 'teapot-body', geometry: body, colour: COLOURS.teapotBody },
        { name: 'teapot-lid', geometry: lid, colour: COLOURS.teapotLid },
      ];
    }
    case 'bunny':
      return [{ name: 'bunny', geometry: bunnyGeometry(), colour: COLOURS.bunny }];
    case 'torus-knot': {
      const tubular = segmentsHint(detail, 256, 16, 4096);
      return [{
        name: 'torus-knot',
        geometry: new THREE.TorusKnotGeometry(0.7, 0.25, tubular, Math.max(8, Math.round(tubular / 8))),
        colour: COLOURS.torusKnot,
      }];
    }
    case 'sphere': {
      const { width, height } = sphereSegments(detail ?? 4000);
      return [{ name: 'sphere', geometry: new THREE.SphereGeometry(1, width, height), colour: COLOURS.sphere }];
    }
    case 'box': {
      const s = segmentsHint(detail, 16, 1, 256);
      return [{ name: 'box', geometry: new THREE.BoxGeometry(2, 2, 2, s, s, s), colour: COLOURS.box }];
    }
    case 'cylinder': {
      const radial = segmentsHint(detail, 64, 8, 2048);
      return [{
        name: 'cylinder',
        geometry: new THREE.CylinderGeometry(0.6, 0.6, 2, radial, Math.max(8, Math.round(radial / 2))),
        colour: COLOURS.cylinder,
      }];
    }
    default:
      throw new RangeError(`unknown built-in model '${String(name)}' (expected one of ${BUILTIN_MODELS.join(', ')})`);
  }
}

function segmentsHint(detail: number | undefined, fallback: number, min: number, max: number): number {
  if (detail === undefined || !Number.isFinite(detail)) return fallback;
  return Math.min(max, Math.max(min, Math.round(detail)));
}

/** SphereGeometry(w, h) has (w+1)(h+1) vertices; with w = 2h that is ≈ 2h² for large h. */
function sphereSegments(vertexCount: number): { width: number; height: number } {
  const target = Math.max(24, Math.min(Number.isFinite(vertexCount) ? vertexCount : 4000, 20_000_000));
  const height = Math.max(3, Math.round((-3 + Math.sqrt(9 - 8 * (1 - target))) / 4));
  return { width: 2 * height, height };
}

function bunnyGeometry(): THREE.BufferGeometry {
  const positions = new Float32Array(bunnyPositions.length * 3);
  bunnyPositions.forEach((p, i) => positions.set(p, i * 3));
  const index: number[] = [];
  for (const cell of bunnyCells) index.push(cell[0], cell[1], cell[2]);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  return geometry;
}

/** Translate/scale all parts together so their joint box is centred with largest extent MODEL_SIZE. */
function normaliseParts(geometries: THREE.BufferGeometry[]): void {
  const box = new THREE.Box3();
  for (const g of geometries) {
    g.computeBoundingBox();
    box.union(g.boundingBox!);
  }
  const size = box.getSize(new THREE.Vector3());
  const centre = box.getCenter(new THREE.Vector3());
  const scale = MODEL_SIZE / Math.max(size.x, size.y, size.z, 1e-12);
  for (const g of geometries) {
    g.translate(-centre.x, -centre.y, -centre.z);
    g.scale(scale, scale, scale);
  }
}
