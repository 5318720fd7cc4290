// glTF (a gltf-transform Document; reading and writing files is the caller's): every primitive's
// POSITION and NORMAL, in world coordinates through the node transforms.
//
// A mesh has one set of vertices however many nodes show it, so it can only be deformed through
// one transform: the first node (in document order) that uses it defines its world transform, and
// a warning says so when a mesh is shared. Meshes used by no node, and skinned meshes (whose node
// transform glTF ignores), are deformed in their own coordinates. Accessors shared between
// primitives are deformed once. Morph targets and tangents are left as they are (with a warning).
import type { Accessor, Document, Mesh, Node, Primitive } from '@gltf-transform/core';
import {
  affineFromMat4, applyLinear, applyTransposed, invertLinear, sameAffine, type Affine,
} from './affine.js';
import { MeshFormatError } from './formatError.js';
import { IntList } from './growableArrays.js';
import type { MeshDocument, NormalRefs } from './meshDocument.js';

interface PositionRun {
  readonly accessor: Accessor;
  /** The primitives drawing these vertices, with where they are (for per-vertex attributes such as _WEIGHT). */
  readonly primitives: Array<{ primitive: Primitive; where: string }>;
  /** First vertex of this accessor in the flat positions. */
  readonly first: number;
  readonly world: Affine;
  readonly inverse: Float64Array;
}

interface NormalRun {
  readonly accessor: Accessor;
  /** First normal of this accessor in the flat normals. */
  readonly first: number;
  /** The positions this normal accessor goes with (same vertex order). */
  readonly positions: PositionRun;
}

const IDENTITY: Affine = affineFromMat4([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export class GltfMeshDocument implements MeshDocument {
  readonly positions: Float64Array;
  readonly normals: Float64Array | null;
  readonly normalRefs: NormalRefs | null;

  /** @internal use gltfMeshDocument */
  constructor(
    readonly document: Document,
    private readonly positionRuns: readonly PositionRun[],
    private readonly normalRuns: readonly NormalRun[],
    private readonly restPositions: Float64Array,
    private readonly restNormals: Float64Array,
    normalRefs: NormalRefs,
    /** Things the caller should tell the user (shared meshes, skipped data). */
    readonly warnings: readonly string[],
  ) {
    this.positions = restPositions.slice();
    this.normals = restNormals.length > 0 ? restNormals.slice() : null;
    this.normalRefs = this.normals ? normalRefs : null;
  }

  /**
   * Vertex attribute `name` (a custom one such as `_WEIGHT`: SCALAR, float or normalized unsigned
   * byte/short, which read as [0, 1]), one per vertex, from the first primitive of each POSITION
   * accessor that has it; every deformed vertex needs one.
   */
  vertexScalar(name: string): Float64Array {
    const out = new Float64Array(this.positions.length / 3);
    for (const run of this.positionRuns) {
      const found = run.primitives.find(({ primitive }) => primitive.getAttribute(name));
      if (!found) throw new MeshFormatError(`${run.primitives[0].where}: no "${name}" vertex attribute`);
      const accessor = found.primitive.getAttribute(name)!;
      if (accessor.getType() !== 'SCALAR') throw new MeshFormatError(`${found.where}: ${name} is ${accessor.getType()}, expected SCALAR`);
      const type = accessor.getComponentType();
      const float = type === 5126, normalized = accessor.getNormalized() && (type === 5121 || type === 5123);
      if (!float && !normalized) throw new MeshFormatError(`${found.where}: ${name} must be float or normalized unsigned byte/short (glTF's rule for weights)`);
      const count = accessor.getCount();
      if (count !== run.accessor.getCount()) throw new MeshFormatError(`${found.where}: ${name} has ${count} values for ${run.accessor.getCount()} vertices`);
      const element = [0];
      for (let v = 0; v < count; v++) out[run.first + v] = accessor.getElement(v, element)[0];
    }
    return out;
  }

  /** @internal The deformed POSITION accessors with their primitives, in vertex order (gltfWeights.ts writes per vertex). */
  get vertexRuns(): ReadonlyArray<Pick<PositionRun, 'accessor' | 'primitives' | 'first'>> {
    return this.positionRuns;
  }

  /** Writes the current (world) positions and normals back into the document's accessors. */
  apply(): void {
    const local = new Float64Array(3), world = new Float64Array(3);
    for (const run of this.positionRuns) {
      const count = run.accessor.getCount();
      for (let v = 0; v < count; v++) {
        const o = 3 * (run.first + v);
        if (sameTriple(this.positions, this.restPositions, o)) continue; // keep untouched values bit-exact
        world[0] = this.positions[o] - run.world.t[0];
        world[1] = this.positions[o + 1] - run.world.t[1];
        world[2] = this.positions[o + 2] - run.world.t[2];
        applyLinear(run.inverse, world, 0, local, 0);
        setElement(run.accessor, v, local);
      }
    }
    if (!this.normals) return;
    for (const run of this.normalRuns) {
      const count = run.accessor.getCount();
      for (let v = 0; v < count; v++) {
        const o = 3 * (run.first + v);
        if (sameTriple(this.normals, this.restNormals, o)) continue;
        // World normals came from the inverse-transpose; its inverse is the transpose of the linear part.
        applyTransposed(run.positions.world.m, this.normals, o, local, 0);
        const length = Math.hypot(local[0], local[1], local[2]);
        if (length > 0) for (let c = 0; c < 3; c++) local[c] /= length;
        setElement(run.accessor, v, local);
      }
    }
  }
}

function sameTriple(a: Float64Array, b: Float64Array, o: number): boolean {
  return Object.is(a[o], b[o]) && Object.is(a[o + 1], b[o + 1]) && Object.is(a[o + 2], b[o + 2]);
}

/** Integer accessors that are not normalized hold whole numbers: round rather than truncate. */
function setElement(accessor: Accessor, index: number, value: Float64Array): void {
  const array = accessor.getArray();
  if (!accessor.getNormalized() && array && !(array instanceof Float32Array)) {
    for (let c = 0; c < 3; c++) value[c] = Math.round(value[c]);
  }
  accessor.setElement(index, value as unknown as number[]);
}

function meshLabel(mesh: Mesh, index: number): string {
  return mesh.getName() ? `mesh "${mesh.getName()}"` : `mesh ${index}`;
}

function nodeLabel(node: Node): string {
  return node.getName() ? `node "${node.getName()}"` : 'an unnamed node';
}

export function gltfMeshDocument(document: Document): GltfMeshDocument {
  const root = document.getRoot();
  const warnings: string[] = [];
  const firstNode = new Map<Mesh, Node>();
  const useCount = new Map<Mesh, number>();
  for (const node of root.listNodes()) {
    const mesh = node.getMesh();
    if (!mesh) continue;
    if (!firstNode.has(mesh)) firstNode.set(mesh, node);
    useCount.set(mesh, (useCount.get(mesh) ?? 0) + 1);
  }

  const positionRuns: PositionRun[] = [], normalRuns: NormalRun[] = [];
  const runOfPosition = new Map<Accessor, PositionRun>();
  const seenNormals = new Set<Accessor>();
  let vertexCount = 0, normalCount = 0;
  let morphWarned = false, tangentWarned = false;

  root.listMeshes().forEach((mesh, meshIndex) => {
    const label = meshLabel(mesh, meshIndex);
    const node = firstNode.get(mesh);
    const uses = useCount.get(mesh) ?? 0;
    let world = IDENTITY;
    if (node && node.getSkin()) {
      warnings.push(`${label} is skinned: deformed in its bind-pose coordinates, not through ${nodeLabel(node)}`);
    } else if (node) {
      world = affineFromMat4(node.getWorldMatrix());
    }
    if (uses > 1) {
      warnings.push(`${label} is used by ${uses} nodes: deformed through the transform of the first, ${nodeLabel(node!)}; the others show the same deformed mesh`);
    }
    const inverse = invertLinear(world.m);
    if (!inverse) {
      warnings.push(`${label} is left as is: ${nodeLabel(node!)} has a singular (zero-scale) world transform`);
      return;
    }
    mesh.listPrimitives().forEach((primitive, primitiveIndex) => {
      const where = `${label} primitive ${primitiveIndex}`;
      const position = primitive.getAttribute('POSITION');
      if (!position) return;
      if (position.getType() !== 'VEC3') throw new MeshFormatError(`${where}: POSITION is ${position.getType()}, expected VEC3`);
      let run = runOfPosition.get(position);
      if (!run) {
        run = { accessor: position, primitives: [], first: vertexCount, world, inverse };
        runOfPosition.set(position, run);
        positionRuns.push(run);
        vertexCount += position.getCount();
      }
      run.primitives.push({ primitive, where });
      if (run.primitives.length > 1 && !sameAffine(run.world, world)) {
        warnings.push(`${where}: its POSITION accessor is shared with a mesh under another transform; deformed once, through the first`);
      }
      if (primitive.listTargets().length > 0 && !morphWarned) {
        morphWarned = true;
        warnings.push(`${where} has morph targets: they are left as they are`);
      }
      if (primitive.getAttribute('TANGENT') && !tangentWarned) {
        tangentWarned = true;
        warnings.push(`${where} has tangents: they are left as they are`);
      }
      const normal = primitive.getAttribute('NORMAL');
      if (normal && !seenNormals.has(normal) && normal.getType() === 'VEC3' && normal.getCount() === position.getCount()) {
        seenNormals.add(normal);
        normalRuns.push({ accessor: normal, first: normalCount, positions: run });
        normalCount += normal.getCount();
      }
    });
  });
  if (vertexCount === 0) throw new MeshFormatError('glTF has no mesh primitive with a POSITION attribute');

  const positions = new Float64Array(3 * vertexCount);
  const element = new Float64Array(3);
  for (const run of positionRuns) {
    const count = run.accessor.getCount();
    for (let v = 0; v < count; v++) {
      run.accessor.getElement(v, element as unknown as number[]);
      if (!Number.isFinite(element[0]) || !Number.isFinite(element[1]) || !Number.isFinite(element[2])) {
        throw new MeshFormatError(`POSITION accessor "${run.accessor.getName() || '(unnamed)'}": vertex ${v} has a non-finite coordinate (${element.join(', ')})`);
      }
      applyLinear(run.world.m, element, 0, positions, 3 * (run.first + v), run.world.t);
    }
  }
  const normals = new Float64Array(3 * normalCount);
  const normalIndex = new IntList(normalCount || 1), vertexIndex = new IntList(normalCount || 1);
  let n = 0;
  for (const run of normalRuns) {
    const count = run.accessor.getCount();
    const toWorld = transposed(run.positions.inverse); // the inverse-transpose takes normals to world
    for (let v = 0; v < count; v++, n++) {
      run.accessor.getElement(v, element as unknown as number[]);
      applyLinear(toWorld, element, 0, normals, 3 * n);
      // Normal v sits at vertex v of the primitive's POSITION accessor.
      normalIndex.push(n);
      vertexIndex.push(run.positions.first + v);
    }
  }
  return new GltfMeshDocument(document, positionRuns, normalRuns, positions, normals,
    { normal: normalIndex.toArray(), vertex: vertexIndex.toArray() }, warnings);
}

function transposed(m: Float64Array): Float64Array {
  return Float64Array.of(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]);
}

/** World-space xyz of every deformable vertex of the document (what `gltfMeshDocument` deforms). */
export function readGltfPositions(document: Document): Float64Array {
  return gltfMeshDocument(document).positions;
}
