// A cage: the closed, consistently oriented, manifold triangle mesh that cage coordinates (mean
// value, Green) are defined on. Faces are outward-facing (counter-clockwise seen from outside), so
// the signed volume is positive. Polygons given on input are fanned into triangles.
import { FfdError } from '../errors.js';
import { signedVolume } from '../solve/meshVolume.js';

export interface Cage {
  /** xyz per cage vertex. */
  readonly vertices: Float64Array;
  /** Three vertex indices per triangle, outward-facing. */
  readonly triangles: Uint32Array;
}

/** A face is degenerate when its doubled area is below this fraction of the squared cage diagonal. */
const DEGENERATE_AREA = 1e-14;

/** Fans polygons (each 3 or more vertex indices, 0-based) into triangles. */
export function triangulateFaces(faces: readonly (readonly number[])[]): Uint32Array {
  let count = 0;
  faces.forEach((face, f) => {
    if (face.length < 3) throw new FfdError(`cage face ${f} has ${face.length} vertices; a face needs at least 3`);
    count += face.length - 2;
  });
  const out = new Uint32Array(3 * count);
  let t = 0;
  for (const face of faces) {
    for (let c = 2; c < face.length; c++) { out[t++] = face[0]; out[t++] = face[c - 1]; out[t++] = face[c]; }
  }
  return out;
}

/** A validated cage from vertices and polygons (or triangles); throws an FfdError naming what is wrong. */
export function makeCage(vertices: ArrayLike<number>, faces: readonly (readonly number[])[] | Uint32Array): Cage {
  const triangles = faces instanceof Uint32Array ? faces.slice() : triangulateFaces(faces);
  const cage = { vertices: Float64Array.from(vertices), triangles };
  validateCage(cage);
  return cage;
}

/** The length of the cage's bounding-box diagonal (the scale tolerances are relative to). */
export function cageDiagonal(vertices: ArrayLike<number>): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < vertices.length; i++) {
    const a = i % 3;
    if (vertices[i] < lo[a]) lo[a] = vertices[i];
    if (vertices[i] > hi[a]) hi[a] = vertices[i];
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/**
 * Checks that `cage` is a closed, manifold, consistently and outward oriented triangle mesh with no
 * degenerate face and no unused vertex. Faces and vertices in messages are numbered from 0.
 */
export function validateCage(cage: Cage): void {
  const { vertices, triangles } = cage;
  if (vertices.length % 3 !== 0) throw new FfdError(`cage vertices: ${vertices.length} numbers is not a whole number of xyz triples`);
  const n = vertices.length / 3;
  if (n < 4) throw new FfdError(`a cage needs at least 4 vertices, got ${n}`);
  for (let i = 0; i < vertices.length; i++) {
    if (!Number.isFinite(vertices[i])) throw new FfdError(`cage vertex ${Math.floor(i / 3)} has a non-finite coordinate (${vertices[i]})`);
  }
  if (triangles.length % 3 !== 0 || triangles.length === 0) throw new FfdError('cage triangles: expected 3 vertex indices per triangle, and at least one triangle');
  const used = new Uint8Array(n);
  for (let t = 0; t < triangles.length; t++) {
    if (triangles[t] >= n) throw new FfdError(`cage face ${Math.floor(t / 3)} refers to vertex ${triangles[t]}, but the cage has ${n}`);
    used[triangles[t]] = 1;
  }
  const unused = used.indexOf(0);
  if (unused >= 0) throw new FfdError(`cage vertex ${unused} is in no face`);
  checkDegenerate(vertices, triangles);
  checkEdges(n, triangles);
  const volume = signedVolume(vertices, triangles);
  if (volume < 0) throw new FfdError(`the cage is inside out (signed volume ${volume} < 0): its faces point inwards; flip it (flipCage, or reverse each face's vertex order)`);
}

function checkDegenerate(vertices: Float64Array, triangles: Uint32Array): void {
  const diagonal = cageDiagonal(vertices);
  const limit = DEGENERATE_AREA * diagonal * diagonal;
  for (let t = 0; t < triangles.length; t += 3) {
    const a = 3 * triangles[t], b = 3 * triangles[t + 1], c = 3 * triangles[t + 2];
    const ux = vertices[b] - vertices[a], uy = vertices[b + 1] - vertices[a + 1], uz = vertices[b + 2] - vertices[a + 2];
    const vx = vertices[c] - vertices[a], vy = vertices[c + 1] - vertices[a + 1], vz = vertices[c + 2] - vertices[a + 2];
    const area2 = Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    if (!(area2 > limit)) throw new FfdError(`cage face ${t / 3} (vertices ${triangles[t]}, ${triangles[t + 1]}, ${triangles[t + 2]}) is degenerate: it has no area`);
  }
}

/**
 * Every undirected edge must be used by exactly two faces, once in each direction: once is an open
 * boundary, more is non-manifold, twice the same way is an orientation flip between the two faces.
 */
function checkEdges(n: number, triangles: Uint32Array): void {
  // key: lo * n + hi (exact below 2^53); value: [uses, face of the lo->hi use + 1, face of the hi->lo use + 1]
  const edges = new Map<number, [number, number, number]>();
  for (let t = 0; t < triangles.length; t++) {
    const f = Math.floor(t / 3);
    const a = triangles[t], b = triangles[f * 3 + ((t + 1) % 3)];
    const lo = Math.min(a, b), hi = Math.max(a, b);
    const key = lo * n + hi;
    let entry = edges.get(key);
    if (!entry) { entry = [0, 0, 0]; edges.set(key, entry); }
    entry[0]++;
    const slot = a < b ? 1 : 2;
    if (entry[0] <= 2 && entry[slot] !== 0) {
      throw new FfdError(`cage faces are not consistently oriented: faces ${entry[slot] - 1} and ${f} both run edge ${a}–${b} the same way (at face ${f}); reverse one of them`);
    }
    entry[slot] = f + 1;
  }
  for (const [key, [uses, fa, fb]] of edges) {
    const lo = Math.floor(key / n), hi = key - lo * n;
    if (uses === 1) throw new FfdError(`the cage is not closed: edge ${lo}–${hi} (face ${Math.max(fa, fb) - 1}) is an open boundary edge, used by one face`);
    if (uses > 2) throw new FfdError(`the cage is not manifold: edge ${lo}–${hi} is used by ${uses} faces (at most 2)`);
  }
}

/** The same cage with every face reversed: turns an inside-out cage outward. */
export function flipCage(cage: Cage): Cage {
  const triangles = cage.triangles.slice();
  for (let t = 0; t < triangles.length; t += 3) { const b = triangles[t + 1]; triangles[t + 1] = triangles[t + 2]; triangles[t + 2] = b; }
  return { vertices: cage.vertices.slice(), triangles };
}

/** Throws unless `posed` holds one xyz per vertex of `cage`, all finite. */
export function checkPosed(cage: Cage, posed: ArrayLike<number>, name = 'posed cage'): void {
  if (posed.length !== cage.vertices.length) throw new FfdError(`${name}: ${posed.length / 3} vertices, the cage has ${cage.vertices.length / 3}`);
  for (let i = 0; i < posed.length; i++) {
    if (!Number.isFinite(posed[i])) throw new FfdError(`${name}: vertex ${Math.floor(i / 3)} has a non-finite coordinate (${posed[i]})`);
  }
}
