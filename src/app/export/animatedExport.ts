// "Export GLB (animated)": the model with one morph target per key and the timeline as a glTF weights
// animation (src/io/morphBake.ts), so engines replay the editor's animation. Loaded on demand (its own
// chunk: gltf-transform and the three.js exporter are not needed to edit). The editor runs the long
// part (bakeAnimatedGlb) in the export worker (assets/export/exportOffThread.ts); this is the same on the
// calling thread.
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { WebIO } from '@gltf-transform/core';
import type { LatticeAnimation } from '../../core/index.js';
import { encodeGlb, gltfIO } from '../../io/meshBytes.js';
import { bakeMorphAnimation } from '../../io/morphBake.js';
import type { MorphTargetReport } from '../../io/morphTargets.js';
import { collectMeshes } from '../../three/boundMesh.js';
import type { SceneModel } from '../model/sceneModel.js';

export interface AnimatedGlb {
  bytes: Uint8Array;
  report: MorphTargetReport;
  warnings: string[];
}

/**
 * An imported glTF/GLB (unsubdivided) is baked from its own bytes, so everything else in the file is
 * kept; anything else (built-ins, other formats, subdivided models) is the rest geometry the editor
 * binds, in the model root's space (the lattice's space), written by three's GLTFExporter and then baked.
 */
export async function exportAnimatedGlb(model: SceneModel, animation: LatticeAnimation): Promise<AnimatedGlb> {
  const own = ownGltfBytes(model);
  const bytes = own ?? new Uint8Array(await new GLTFExporter().parseAsync(restCopy(model, true), { binary: true }) as ArrayBuffer);
  return bakeAnimatedGlb(bytes, animation);
}

/** The imported glTF/GLB's own bytes when the scene is that one model (unsubdivided), else null. */
export function ownGltfBytes(model: SceneModel): Uint8Array | null {
  const own = model.objects.length === 1 && model.ref.kind === 'file' && model.subdivision === 0 && /\.(glb|gltf)$/i.test(model.ref.name);
  return own && model.ref.kind === 'file' ? new Uint8Array(model.ref.bytes) : null;
}

/** glTF/GLB bytes (self-contained) with one morph target per key of `animation` and its weights animation, as GLB. */
export async function bakeAnimatedGlb(bytes: Uint8Array, animation: LatticeAnimation): Promise<AnimatedGlb> {
  const warnings: string[] = [];
  const io = gltfIO(new WebIO(), warnings);
  const isGlb = bytes.length >= 4 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46; // "glTF"
  const document = isGlb
    ? await io.readBinary(bytes)
    : await io.readJSON({ json: JSON.parse(new TextDecoder().decode(bytes)) as never, resources: {} });
  const report = bakeMorphAnimation(document, animation);
  return { bytes: await encodeGlb(io, document), report, warnings: [...warnings, ...report.warnings] };
}

/**
 * The bound meshes at rest, in root space (identity transforms), sharing index, uv and materials:
 * the geometry bakeMorphAnimation deforms with the editor's lattice. Normals are computed from the rest
 * positions when `normals` (the worker computes them itself, off the page).
 */
export function restCopy(model: SceneModel, normals: boolean): THREE.Object3D {
  const group = new THREE.Group();
  group.name = model.content.name || 'model';
  const meshes = collectMeshes(model.root);
  const rest = model.deformer.restPositionArrays();
  meshes.forEach((mesh, i) => {
    const source = mesh.geometry;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(rest[i]!), 3));
    const uv = source.getAttribute('uv');
    if (uv) g.setAttribute('uv', uv);
    if (source.index) g.setIndex(source.index);
    if (normals) g.computeVertexNormals();
    const material = model.materials.get(mesh) ?? mesh.material;
    const copy = new THREE.Mesh(g, material);
    copy.name = mesh.name;
    group.add(copy);
  });
  return group;
}
