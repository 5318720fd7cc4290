// Points bound to a cage by mean value or Green coordinates, without a weight table: the binding
// keeps 12 bytes a point (bindState.ts; MVC 8 more once a vertex is dragged) and recomputes the terms it needs. A full evaluation runs
// every face for every point; an edit that moves k cage vertices runs only the faces around them
// and adds the change to the previous result (docs/cages.md).
import { FfdError } from '../errors.js';
import { cageDiagonal, checkPosed, validateCage, type Cage } from './cage.js';
import type { BindState } from './bindState.js';
import { mvcEditPass, mvcFullPass, mvcVertexWeights, type MvcEdges } from './mvcPasses.js';
import { cageEdges } from './mvcKernel.js';
import { greenGeometry, type GreenGeometry } from './greenKernel.js';
import { faceNormals, greenEditPass, greenFaceTerms, greenFullPass } from './greenPasses.js';
import { GREEN_EPSILON } from './greenReference.js';
import { MVC_EPSILON } from './mvcReference.js';
import { createGreenKernel, createMvcKernel } from '../wasm/cageKernels.js';
import type { GreenKernel } from '../wasm/greenLayout.js';
import type { MvcKernel } from '../wasm/mvcLayout.js';
import { CAGE_COORDINATES, type CageCoordinates } from './cageCoordinates.js';

export { CAGE_COORDINATES, type CageCoordinates };

/**
 * Bytes the binding keeps per point (beyond the points and the output): 12, and for MVC 8 more
 * once a single vertex is edited (its weights, so that dragging it again is a multiply-add a point).
 */
export const CAGE_BYTES_PER_POINT = 20;

/** The fast kernels a binding runs (each defaults to wasm SIMD where available, else its twin). */
export interface CageKernels { readonly mvcKernel?: MvcKernel; readonly greenKernel?: GreenKernel }

export class CageBinding {
  private readonly state: BindState;
  /** Green: the rest cage's normals, edges and edge normals. */
  private readonly geometry: GreenGeometry | null;
  /** The posed cage the last evaluate or edit wrote `out` for. */
  private readonly current: Float64Array;
  /** Green: s_f n'_f of `current`, per face. */
  private readonly terms: Float64Array;
  /** Faces around each vertex: faceStart[j]..faceStart[j+1] in faceList. */
  private readonly faceStart: Int32Array;
  private readonly faceList: Int32Array;
  /** MVC: the cage's edges (angles are per edge). */
  private readonly edges: MvcEdges;
  /** MVC: the fast kernel (wasm SIMD, or its plain-JS twin). */
  private readonly mvc: MvcKernel | null;
  /** MVC: every point's normalised weight of cage vertex `lambdaVertex`, the last one edited alone (a drag moves one vertex many times). */
  /** Green: the fast kernel of the full pass (wasm SIMD, or its plain-JS twin). */
  private readonly green: GreenKernel | null;
  private lambda: Float64Array | null = null;
  private lambdaVertex = -1;

  private constructor(readonly cage: Cage, readonly kind: CageCoordinates, points: Float64Array, kernels: CageKernels) {
    const count = points.length / 3;
    const eps = kind === 'mvc' ? MVC_EPSILON : GREEN_EPSILON;
    this.state = { cage, points, scalar: new Float64Array(count), code: new Int32Array(count), tol: eps * cageDiagonal(cage.vertices) };
    const faces = cage.triangles.length / 3;
    this.geometry = kind === 'green' ? greenGeometry(cage.vertices, cage.triangles, faceNormals(cage.vertices, cage.triangles)) : null;
    this.current = cage.vertices.slice();
    this.terms = new Float64Array(kind === 'green' ? 3 * faces : 0);
    if (kind === 'green') greenFaceTerms(cage.vertices, this.current, cage.triangles, null, this.terms);
    [this.faceStart, this.faceList] = incidentFaces(cage);
    this.edges = cageEdges(cage.vertices.length / 3, cage.triangles);
    this.mvc = kind === 'mvc' ? kernels.mvcKernel ?? createMvcKernel() : null;
    this.green = kind === 'green' ? kernels.greenKernel ?? createGreenKernel() : null;
  }

  /**
   * Binds `points` (xyz triples; kept by reference, not copied) to `cage` (validated here). One
   * full pass; with `posed` and `out`, that pass also writes the deformed points (bind and first
   * evaluation together), else the binding starts at the rest cage and `out` should hold the points.
   * `options.mvcKernel`, `options.greenKernel`: the fast kernels to use (default: wasm SIMD where available, else their twins).
   */
  static bind(cage: Cage, points: Float64Array, kind: CageCoordinates, posed?: Float64Array, out?: Float64Array, options: CageKernels = {}): CageBinding {
    if (!(CAGE_COORDINATES as readonly string[]).includes(kind)) throw new FfdError(`unknown cage coordinates "${kind}" (expected ${CAGE_COORDINATES.join(' or ')})`);
    if (points.length % 3 !== 0) throw new FfdError(`points: ${points.length} numbers is not a whole number of xyz triples`);
    validateCage(cage);
    const binding = new CageBinding(cage, kind, points, options);
    if (posed && out) binding.evaluate(posed, out);
    else binding.fullPass(null, null);
    return binding;
  }

  get pointCount(): number { return this.state.points.length / 3; }

  /** Bytes of every array the binding holds, the points (the caller's) excepted: per point, per cage vertex and per face. */
  retainedBytes(): number {
    const arrays = [this.state.scalar, this.state.code, this.current, ...(this.lambda ? [this.lambda] : []), this.terms, this.faceStart, this.faceList, this.edges.edgeEnds, this.edges.faceEdges];
    const g = this.geometry;
    if (g) arrays.push(g.normals, g.edgeEnds, g.edgeDir, g.edgeLength, g.faceEdges, g.edgeNormals);
    return arrays.reduce((sum, a) => sum + a.byteLength, 0);
  }

  /** Full evaluation: out = the points deformed by the cage posed at `posed`. */
  evaluate(posed: Float64Array, out: Float64Array): void {
    checkPosed(this.cage, posed);
    this.checkOut(out);
    this.current.set(posed);
    if (this.kind === 'green') greenFaceTerms(this.cage.vertices, this.current, this.cage.triangles, null, this.terms);
    this.fullPass(this.current, out);
  }

  /**
   * out (the result of the last evaluate or edit) += the change from that cage to `posed`, from the
   * faces around the vertices that moved: O(points × those faces). `moved`: the vertices that
   * changed, when the caller knows them (else found by comparing with the last cage).
   */
  edit(posed: Float64Array, out: Float64Array, moved?: ArrayLike<number>): void {
    checkPosed(this.cage, posed);
    this.checkOut(out);
    const n = posed.length / 3;
    const list = moved ? Int32Array.from(moved) : changedVertices(this.current, posed);
    for (const j of list) if (!(j >= 0 && j < n)) throw new FfdError(`moved vertex ${j} is not a cage vertex (0..${n - 1})`);
    if (list.length === 0) return;
    const delta = new Float64Array(posed.length);
    for (const j of list) for (let a = 0; a < 3; a++) delta[3 * j + a] = posed[3 * j + a] - this.current[3 * j + a];
    const faces = this.facesAround(list);
    const involved = cornersOf(this.cage.triangles, faces, n);
    if (this.kind === 'mvc' && list.length === 1) this.editOne(list[0], delta, faces, involved, out);
    else if (this.kind === 'mvc') mvcEditPass(this.state, this.edges, this.mvc!, delta, faces, involved, out);
    else {
      const before = this.terms.slice();
      for (const j of list) for (let a = 0; a < 3; a++) this.current[3 * j + a] = posed[3 * j + a];
      greenFaceTerms(this.cage.vertices, this.current, this.cage.triangles, faces, this.terms);
      const dTerms = new Float64Array(this.terms.length);
      for (const f of faces) for (let a = 0; a < 3; a++) dTerms[3 * f + a] = this.terms[3 * f + a] - before[3 * f + a];
      greenEditPass(this.state, this.geometry!, delta, faces, involved, dTerms, out);
    }
    for (const j of list) for (let a = 0; a < 3; a++) this.current[3 * j + a] = posed[3 * j + a];
  }

  /** The distinct faces around the vertices `list`. */
  facesAround(list: ArrayLike<number>): Int32Array {
    const seen = new Set<number>();
    for (let q = 0; q < list.length; q++) {
      for (let k = this.faceStart[list[q]]; k < this.faceStart[list[q] + 1]; k++) seen.add(this.faceList[k]);
    }
    return Int32Array.from([...seen].sort((a, b) => a - b));
  }

  /** MVC, one vertex j moved by delta[3j..]: out += λ_j δ, with λ_j computed on j's first edit and kept. */
  private editOne(j: number, delta: Float64Array, faces: Int32Array, involved: Int32Array, out: Float64Array): void {
    if (this.lambdaVertex !== j) {
      this.lambda ??= new Float64Array(this.pointCount);
      mvcVertexWeights(this.state, this.edges, this.mvc!, j, faces, involved, this.lambda);
      this.lambdaVertex = j;
    }
    const lambda = this.lambda!, dx = delta[3 * j], dy = delta[3 * j + 1], dz = delta[3 * j + 2];
    for (let i = 0; i < lambda.length; i++) {
      const l = lambda[i];
      out[3 * i] += l * dx; out[3 * i + 1] += l * dy; out[3 * i + 2] += l * dz;
    }
  }

  private fullPass(posed: Float64Array | null, out: Float64Array | null): void {
    if (this.kind === 'mvc') mvcFullPass(this.state, this.edges, this.mvc!, posed, out);
    else greenFullPass(this.state, this.geometry!, this.green!, posed, posed ? this.terms : null, out);
  }

  private checkOut(out: Float64Array): void {
    if (out.length !== this.state.points.length) throw new FfdError(`out: ${out.length} numbers, expected ${this.state.points.length} (3 per point)`);
    if (out.buffer === this.state.points.buffer) throw new FfdError('out: must not share memory with the bound points (the binding reads them as the rest positions)');
  }
}

function incidentFaces(cage: Cage): [Int32Array, Int32Array] {
  const n = cage.vertices.length / 3, t = cage.triangles;
  const start = new Int32Array(n + 1);
  for (let k = 0; k < t.length; k++) start[t[k] + 1]++;
  for (let j = 0; j < n; j++) start[j + 1] += start[j];
  const fill = start.slice(0, n), list = new Int32Array(t.length);
  for (let k = 0; k < t.length; k++) list[fill[t[k]]++] = Math.floor(k / 3);
  return [start, list];
}

function cornersOf(triangles: Uint32Array, faces: Int32Array, n: number): Int32Array {
  const mark = new Uint8Array(n), out: number[] = [];
  for (const f of faces) for (let c = 0; c < 3; c++) { const j = triangles[3 * f + c]; if (!mark[j]) { mark[j] = 1; out.push(j); } }
  return Int32Array.from(out);
}

function changedVertices(before: Float64Array, after: Float64Array): Int32Array {
  const out: number[] = [];
  for (let j = 0; j < after.length / 3; j++) {
    if (after[3 * j] !== before[3 * j] || after[3 * j + 1] !== before[3 * j + 1] || after[3 * j + 2] !== before[3 * j + 2]) out.push(j);
  }
  return Int32Array.from(out);
}
