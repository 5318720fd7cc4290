// Cages as Wavefront OBJ: the vertices with the OBJ reader (obj.ts), the polygons from the `f`
// lines (1-based or negative indices, `v/vt/vn` corners), fanned into triangles; and a cage
// written back as `v` and `f` lines. Problems are MeshFormatError naming the line.
import { formatFloat64 } from './numberText.js';
import { MeshFormatError } from './formatError.js';
import { parseObj } from './obj.js';
import { latin1ToBytes } from './latin1.js';
import { triangulateFaces, type Cage } from '../core/cage/cage.js';

/** The vertices and triangles of an OBJ file, unvalidated (validateCage says what is wrong as a cage). */
export function readObjCage(source: string | Uint8Array): Cage {
  const vertices = parseObj(source).positions;
  const text = typeof source === 'string' ? source : new TextDecoder('latin1').decode(source);
  const n = vertices.length / 3;
  const faces: number[][] = [];
  let defined = 0;
  text.split(/\r?\n/).forEach((raw, i) => {
    const words = raw.replace(/#.*/, '').trim().split(/\s+/);
    if (words[0] === 'v') defined++;
    if (words[0] !== 'f') return;
    faces.push(words.slice(1).map((word) => {
      const k = Number(word.split('/')[0]);
      const v = k < 0 ? defined + k : k - 1;
      if (!Number.isInteger(k) || k === 0 || v < 0 || v >= n) throw new MeshFormatError(`line ${i + 1}: face refers to vertex "${word}", which does not exist`);
      return v;
    }));
  });
  if (faces.length === 0) throw new MeshFormatError('no faces ("f" lines): a cage is a closed mesh');
  try {
    return { vertices, triangles: triangulateFaces(faces) };
  } catch (e) {
    throw new MeshFormatError((e as Error).message);
  }
}

/** The cage as OBJ text: `v` lines with `vertices` (default: the cage's own), `f` lines 1-based. */
export function writeObjCage(cage: Cage, vertices: Float64Array = cage.vertices, comment?: string): Uint8Array {
  const lines: string[] = [];
  if (comment) lines.push(`# ${comment}`);
  for (let i = 0; i < vertices.length; i += 3) lines.push(`v ${formatFloat64(vertices[i])} ${formatFloat64(vertices[i + 1])} ${formatFloat64(vertices[i + 2])}`);
  const t = cage.triangles;
  for (let k = 0; k < t.length; k += 3) lines.push(`f ${t[k] + 1} ${t[k + 1] + 1} ${t[k + 2] + 1}`);
  return latin1ToBytes(`${lines.join('\n')}\n`);
}
