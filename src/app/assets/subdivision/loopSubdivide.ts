import { buildEdgeMap, type EdgeMap } from './edgeMap.js';
import { markCreases } from './creases.js';
import { loopRefine, type RefineMesh } from './loopRefine.js';
import { buildOutput } from './output.js';
import { weldAttributes, weldPositions } from './weld.js';
import {
  DEFAULT_CREASE_ANGLE, DEFAULT_WELD_TOLERANCE, MAX_OUTPUT_TRIANGLES, MAX_SUBDIVISION_LEVEL, SubdivisionCancelled,
  type FaceGroup, type SubdivisionHooks, type SubdivisionMesh, type SubdivisionResult, type SubdivisionSettings,
} from './types.js';

/**
 * Welded, indexed Loop subdivision over typed arrays.
 *
 * 1. Weld positions (tolerance relative to the model's size), so UV and normal seams of the input do not
 *    crack the surface; drop triangles that collapse (two corners on one welded vertex, e.g. at a pole).
 * 2. Mark creases: manifold edges whose faces meet at more than `creaseAngle`, and `hardEdges`.
 * 3. Refine the welded mesh `level` times with Loop's stencils (boundary, crease and non-manifold edges use
 *    the curve rules), and in lockstep a face-varying twin carrying the UVs/colours: its vertices are the
 *    input's (position, attribute value) pairs, so the same stencils run restricted to each UV chart (a chart
 *    border is a boundary there).
 * 4. Split vertices where the attributes or the smoothing groups (separated by creases) differ, with
 *    area-weighted normals per smoothing group.
 */
export function loopSubdivide(input: SubdivisionMesh, level: number, settings: SubdivisionSettings = {},
  hooks: SubdivisionHooks = {}): SubdivisionResult {
  // work units: refining a level costs ~ its input faces, the output pass ~ the final faces
  let total = 0.2;
  for (let l = 0; l < level; l++) total += 4 ** l;
  // the output pass works on the finest mesh (4× the last refinement's input): measured ~1 unit per face
  const outputUnits = 4 ** level;
  total += outputUnits;
  const report = (units: number, atLevel: number): void => {
    if (hooks.isCancelled?.()) throw new SubdivisionCancelled();
    hooks.onProgress?.({ fraction: Math.min(1, units / total), level: atLevel });
  };
  const surface = subdivideSurface(input, level, settings, report);
  const before = total - outputUnits;
  const out = buildOutput(surface.mesh, surface.twin, (f) => report(before + f * outputUnits, level + 1));
  report(total, level + 1);
  return {
    positions: out.positions,
    normals: out.normals,
    attributes: out.attributes,
    attributeSize: out.attributes ? input.attributeSize : 0,
    index: out.index,
    groups: refinedGroups(input.groups, surface.kept, surface.kept.length, 4 ** level),
    surfaceVertexCount: surface.mesh.vertexCount,
  };
}

/** The welded surface after `level` refinements, and its face-varying twin (steps 1–3 above). */
export interface SubdividedSurface {
  mesh: RefineMesh;
  twin: RefineMesh | null;
  /** The input triangle each level-0 face came from (collapsed triangles dropped). */
  kept: Uint32Array;
}

/** Steps 1–3; `report(unitsDone, level)` hears progress in the units of `loopSubdivide`. */
export function subdivideSurface(input: SubdivisionMesh, level: number, settings: SubdivisionSettings = {},
  report: (units: number, level: number) => void = () => {}): SubdividedSurface {
  validate(input, level);
  const creaseAngle = settings.creaseAngle ?? DEFAULT_CREASE_ANGLE;
  const tolerance = (settings.weldTolerance ?? DEFAULT_WELD_TOLERANCE) * Math.max(extentOf(input.positions), 1e-30);
  const cornerCount = input.index ? input.index.length : input.positions.length / 3;
  const inputFaces = cornerCount / 3;
  report(0, 0);

  const welded = weldPositions(input.positions, tolerance);
  const corner = (c: number): number => (input.index ? input.index[c] : c);
  const kept = new Uint32Array(inputFaces); // input triangle per kept face
  let faceCount = 0;
  const faces = new Uint32Array(cornerCount);
  for (let t = 0; t < inputFaces; t++) {
    const a = welded.remap[corner(3 * t)], b = welded.remap[corner(3 * t + 1)], c = welded.remap[corner(3 * t + 2)];
    if (a === b || b === c || c === a) continue; // collapsed: no area, no edges of its own
    faces[3 * faceCount] = a;
    faces[3 * faceCount + 1] = b;
    faces[3 * faceCount + 2] = c;
    kept[faceCount++] = t;
  }
  const keptFaces = faces.slice(0, 3 * faceCount);
  const edges = buildEdgeMap(keptFaces, welded.count);
  let hard: Uint32Array | null = input.hardEdges ? input.hardEdges.map((v) => welded.remap[v]) : null;
  if (settings.hardNormalAngle !== undefined && input.normals) {
    const split = normalSplitEdges(edges, keptFaces, kept, corner, input.normals, settings.hardNormalAngle);
    hard = hard ? Uint32Array.from([...hard, ...split]) : split;
  }
  const creases = markCreases(welded.positions, keptFaces, edges, creaseAngle, hard);
  let mesh: RefineMesh = { points: welded.positions, dim: 3, vertexCount: welded.count, faces: keptFaces, creases };
  let twin = input.attributes && input.attributeSize > 0 ? attributeTwin(input, welded.remap, kept, faceCount, corner) : null;
  let done = 0.2;
  report(done, 1);

  for (let l = 0; l < level; l++) {
    const units = 4 ** l;
    const share = twin ? 0.75 : 1;
    mesh = loopRefine(mesh, (f) => report(done + f * share * units, l + 1));
    if (twin) twin = loopRefine(twin, (f) => report(done + (share + f * (1 - share)) * units, l + 1));
    done += units;
    report(done, l + 1);
  }
  return { mesh, twin, kept: kept.slice(0, faceCount) };
}

/**
 * Edges (as welded vertex pairs) where the input's normals split: at either end, the corners of the
 * edge's two faces are input vertices whose normals differ by more than `degrees`.
 */
function normalSplitEdges(edges: EdgeMap, faces: Uint32Array, kept: Uint32Array, corner: (c: number) => number,
  normals: Float32Array, degrees: number): Uint32Array {
  const cosLimit = Math.cos((degrees * Math.PI) / 180);
  const out: number[] = [];
  const inputVertex = (f: number, v: number): number => {
    const k = faces[3 * f] === v ? 0 : faces[3 * f + 1] === v ? 1 : 2;
    return corner(3 * kept[f] + k);
  };
  for (let e = 0; e < edges.count; e++) {
    if (edges.faceCount[e] !== 2) continue;
    const f0 = Math.floor(edges.halfEdges[2 * e] / 3), f1 = Math.floor(edges.halfEdges[2 * e + 1] / 3);
    for (let end = 0; end < 2; end++) {
      const v = edges.vertices[2 * e + end];
      const i = 3 * inputVertex(f0, v), j = 3 * inputVertex(f1, v);
      const li = Math.hypot(normals[i], normals[i + 1], normals[i + 2]), lj = Math.hypot(normals[j], normals[j + 1], normals[j + 2]);
      if (li === 0 || lj === 0) continue;
      const cos = (normals[i] * normals[j] + normals[i + 1] * normals[j + 1] + normals[i + 2] * normals[j + 2]) / (li * lj);
      if (cos < cosLimit) {
        out.push(edges.vertices[2 * e], edges.vertices[2 * e + 1]);
        break;
      }
    }
  }
  return Uint32Array.from(out);
}

function attributeTwin(input: SubdivisionMesh, remap: Uint32Array, kept: Uint32Array, faceCount: number,
  corner: (c: number) => number): RefineMesh {
  const size = input.attributeSize;
  const { remap: attrRemap, values, count } = weldAttributes(remap, input.attributes!, size);
  const faces = new Uint32Array(3 * faceCount);
  for (let f = 0; f < faceCount; f++) {
    for (let k = 0; k < 3; k++) faces[3 * f + k] = attrRemap[corner(3 * kept[f] + k)];
  }
  return { points: values, dim: size, vertexCount: count, faces, creases: new Uint8Array(3 * faceCount) };
}

/** Material groups of the result: runs of consecutive output faces from input faces of one group. */
function refinedGroups(groups: FaceGroup[], kept: Uint32Array, faceCount: number, children: number): FaceGroup[] {
  if (groups.length === 0) return [];
  const out: FaceGroup[] = [];
  const materialOf = (t: number): number => {
    for (const g of groups) if (3 * t >= g.start && 3 * t < g.start + g.count) return g.materialIndex;
    return -1; // outside every group: three.js does not draw it, neither will we
  };
  let current: FaceGroup | null = null;
  for (let f = 0; f < faceCount; f++) {
    const m = materialOf(kept[f]);
    if (current && current.materialIndex === m && m >= 0) {
      current.count += 3 * children;
      continue;
    }
    current = m >= 0 ? { start: 3 * children * f, count: 3 * children, materialIndex: m } : null;
    if (current) out.push(current);
  }
  return out;
}

function extentOf(p: Float32Array): number {
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i < p.length; i += 3) {
    if (p[i] < minX) minX = p[i];
    if (p[i] > maxX) maxX = p[i];
    if (p[i + 1] < minY) minY = p[i + 1];
    if (p[i + 1] > maxY) maxY = p[i + 1];
    if (p[i + 2] < minZ) minZ = p[i + 2];
    if (p[i + 2] > maxZ) maxZ = p[i + 2];
  }
  return p.length ? Math.max(maxX - minX, maxY - minY, maxZ - minZ) : 0;
}

function validate(input: SubdivisionMesh, level: number): void {
  if (!Number.isInteger(level) || level < 0 || level > MAX_SUBDIVISION_LEVEL) {
    throw new RangeError(`subdivision level must be an integer 0..${MAX_SUBDIVISION_LEVEL}, got ${level}`);
  }
  const n = input.positions.length / 3;
  if (!Number.isInteger(n)) throw new RangeError(`positions: length ${input.positions.length} is not a multiple of 3`);
  for (let i = 0; i < input.positions.length; i++) {
    if (!Number.isFinite(input.positions[i])) throw new RangeError(`positions[${i}] is not finite (${input.positions[i]})`);
  }
  const corners = input.index ? input.index.length : n;
  if (corners % 3 !== 0) throw new RangeError(`index: ${corners} entries is not a multiple of 3 (triangles only)`);
  const triangles = (corners / 3) * 4 ** level;
  if (triangles > MAX_OUTPUT_TRIANGLES) {
    throw new RangeError(`subdivision level ${level} would make ${triangles.toLocaleString('en-US')} triangles `
      + `(at most ${MAX_OUTPUT_TRIANGLES.toLocaleString('en-US')}): choose a lower level`);
  }
  if (input.index) {
    for (let i = 0; i < input.index.length; i++) {
      if (input.index[i] >= n) throw new RangeError(`index[${i}] = ${input.index[i]} is out of range (${n} vertices)`);
    }
  }
  if (input.hardEdges) {
    for (let i = 0; i < input.hardEdges.length; i++) {
      if (input.hardEdges[i] >= n) throw new RangeError(`hardEdges[${i}] = ${input.hardEdges[i]} is out of range (${n} vertices)`);
    }
  }
  if (input.normals && input.normals.length !== 3 * n) {
    throw new RangeError(`normals: ${input.normals.length} floats for ${n} vertices × 3`);
  }
  if (input.attributes && input.attributes.length !== n * input.attributeSize) {
    throw new RangeError(`attributes: ${input.attributes.length} floats for ${n} vertices × ${input.attributeSize}`);
  }
}
