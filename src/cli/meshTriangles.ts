// Triangles of a mesh file, for `ffd match --preserve-volume` (the io documents carry coordinates
// only). STL: every three corners; OBJ: the `f` lines, polygons fanned. Vertex numbers match the
// document's positions (file order).
import { InputError, UsageError } from './cliErrors.js';
import type { MeshFormat } from '../io/meshFormat.js';

export const TRIANGLE_FORMATS: readonly MeshFormat[] = ['obj', 'stl'];

export function meshTriangles(format: MeshFormat, bytes: Uint8Array, vertexCount: number, file: string): Uint32Array {
  if (format === 'stl') return Uint32Array.from({ length: vertexCount }, (_, i) => i);
  if (format !== 'obj') throw new UsageError(`--preserve-volume ${file}: needs a mesh with triangles in ${TRIANGLE_FORMATS.map((f) => '.' + f).join(' or ')}`);
  const out: number[] = [];
  let vertices = 0;
  new TextDecoder().decode(bytes).split(/\r?\n/).forEach((raw, i) => {
    const words = raw.replace(/#.*/, '').trim().split(/\s+/);
    if (words[0] === 'v') vertices++;
    if (words[0] !== 'f') return;
    const corners = words.slice(1).map((word) => {
      const n = Number(word.split('/')[0]);
      const v = n < 0 ? vertices + n : n - 1;
      if (!Number.isInteger(n) || n === 0 || v < 0 || v >= vertexCount) throw new InputError(file, `line ${i + 1}: face refers to vertex "${word}", which does not exist`);
      return v;
    });
    for (let c = 2; c < corners.length; c++) out.push(corners[0], corners[c - 1], corners[c]);
  });
  if (out.length === 0) throw new InputError(file, 'no faces, so it encloses no volume');
  return Uint32Array.from(out);
}
