// One read, many deformations (ffd bake --frames): remembers what deforming and writing a mesh
// document change, so each frame starts from the input as read, as if it had been read again.
import { GltfMeshDocument } from '../io/gltf.js';
import type { MeshDocument } from '../io/meshDocument.js';

type Numbers = Float32Array | Float64Array | Int8Array | Uint8Array | Int16Array | Uint16Array | Uint32Array;

/** Returns restore(): puts back the positions and normals (and, for glTF, what apply() and the writer set). */
export function keepRestPose(document: MeshDocument): () => void {
  const positions = document.positions.slice();
  const normals = document.normals?.slice();
  const restores: (() => void)[] = [];
  if (document instanceof GltfMeshDocument) {
    const root = document.document.getRoot();
    // apply() writes moved vertices into the POSITION / NORMAL accessors and skips the ones at
    // rest, so a vertex back at rest would keep the previous frame's value without this
    const accessors = new Set(root.listMeshes().flatMap((mesh) => mesh.listPrimitives())
      .flatMap((primitive) => [primitive.getAttribute('POSITION'), primitive.getAttribute('NORMAL')]));
    for (const accessor of accessors) {
      const array = accessor?.getArray() as Numbers | null | undefined;
      if (!accessor || !array) continue;
      const saved = array.slice();
      restores.push(() => (accessor.getArray() as Numbers).set(saved));
    }
    // a .gltf output names its buffers and images after OUT: each frame chooses from the input's
    for (const property of [...root.listBuffers(), ...root.listTextures()]) {
      const uri = property.getURI();
      restores.push(() => void property.setURI(uri));
    }
  }
  return () => {
    document.positions.set(positions);
    if (normals) document.normals!.set(normals);
    for (const restore of restores) restore();
  };
}
