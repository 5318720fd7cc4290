// Per-vertex weights into a glTF document as a SCALAR vertex attribute (`_WEIGHT` by default), in
// the vertex order of gltfMeshDocument (its deformed POSITION accessors, one after the other):
// - a primitive's existing attribute of that name that is float or normalised unsigned byte/short,
//   has one value per vertex and is used only there is written in place, keeping its type
//   (normalised: weight 1 is 255 / 65535, the nearest step), accessor and buffer;
// - otherwise a new float accessor is made (in the POSITION accessor's buffer) and every primitive
//   drawing those vertices gets it under that name (an accessor it replaces and nothing else uses
//   is removed).
// Nothing else in the document changes. vertexScalar reads the weights back.
import type { Accessor, Primitive } from '@gltf-transform/core';
import { MeshFormatError } from './formatError.js';
import type { GltfMeshDocument } from './gltf.js';
import { checkWeights, quantiseWeight } from './weightValues.js';

export const GLTF_WEIGHT_ATTRIBUTE = '_WEIGHT';

const FLOAT = 5126, UNSIGNED_BYTE = 5121, UNSIGNED_SHORT = 5123;

export function setGltfWeights(mesh: GltfMeshDocument, weights: ArrayLike<number>, name = GLTF_WEIGHT_ATTRIBUTE): void {
  // glTF 2.0 §3.7.2.1: application-specific attribute semantics start with an underscore
  if (!/^_\S+$/.test(name)) throw new MeshFormatError(`glTF attribute "${name}": a custom vertex attribute's name starts with "_" (e.g. _WEIGHT)`);
  checkWeights(weights, mesh.positions.length / 3);
  const document = mesh.document;
  for (const run of mesh.vertexRuns) {
    const count = run.accessor.getCount();
    const values = Array.from({ length: count }, (_, v) => weights[run.first + v]);
    const own = new Set(run.primitives.map(({ primitive }) => primitive));
    let target = run.primitives.map(({ primitive }) => primitive.getAttribute(name)).find((a) => a && writableInPlace(a, count, own, name)) ?? null;
    if (target) {
      const type = target.getComponentType();
      const max = type === UNSIGNED_BYTE ? 255 : type === UNSIGNED_SHORT ? 65535 : 0;
      target.setArray(max === 255 ? Uint8Array.from(values, (w) => quantiseWeight(w, max))
        : max === 65535 ? Uint16Array.from(values, (w) => quantiseWeight(w, max)) : Float32Array.from(values));
    } else {
      const buffer = run.accessor.getBuffer() ?? document.getRoot().listBuffers()[0] ?? document.createBuffer();
      target = document.createAccessor().setType('SCALAR').setArray(Float32Array.from(values)).setBuffer(buffer);
    }
    for (const { primitive } of run.primitives) {
      const old = primitive.getAttribute(name);
      if (old === target) continue;
      primitive.setAttribute(name, target);
      if (old && old.listParents().every((parent) => parent.propertyType === 'Root')) old.dispose();
    }
  }
}

/** Float or normalised unsigned byte/short SCALAR, one per vertex, used by these primitives only and once each. */
function writableInPlace(accessor: Accessor, count: number, own: ReadonlySet<Primitive>, name: string): boolean {
  const type = accessor.getComponentType();
  const weightType = type === FLOAT || (accessor.getNormalized() && (type === UNSIGNED_BYTE || type === UNSIGNED_SHORT));
  if (accessor.getType() !== 'SCALAR' || !weightType || accessor.getCount() !== count || accessor.getSparse()) return false;
  return accessor.listParents().every((parent) => {
    if (parent.propertyType === 'Root') return true;
    if (!own.has(parent as Primitive)) return false;
    const primitive = parent as Primitive;
    return primitive.listSemantics().every((semantic) => semantic === name || primitive.getAttribute(semantic) !== accessor);
  });
}
