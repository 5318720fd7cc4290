/**
 * WebAssembly SIMD implementation of the fast mean value kernel (contract: mvcLayout.ts; kernel:
 * mvcKernels.wat, f64x2, two points a pass). The points go through the module's memory in blocks
 * (their coordinates apart, x y z), so the memory stays small whatever the point count.
 * `MvcKernels.create()` returns null where WebAssembly SIMD is unavailable; kernels.ts then hands
 * out the plain-JS twin (mvcTwin.ts).
 */
import { createKernels, KernelInstance, WASM32_BYTES } from './kernelInstance.js';
import { MVC_FAST_DET, MVC_FAST_SIN, type MvcCageRun, type MvcKernel } from './mvcLayout.js';
import { MVC_KERNELS_WASM } from './mvcKernelsBinary.js';

/** Points per block (even: the kernel takes pairs). */
const BLOCK = 4096;

interface KernelExports {
  mvcRun(pairs: number, px: number, py: number, pz: number, W: number, Sx: number, Sy: number, Sz: number, F: number,
    verts: number, values: number, vlist: number, nv: number, edges: number, ne: number, faces: number, signs: number, nf: number,
    vs: number, es: number, tol: number, sinEps: number, detEps: number): void;
}

const align = (bytes: number) => Math.ceil(bytes / 16) * 16;

export class MvcKernels implements MvcKernel {
  private readonly wasm: KernelInstance<KernelExports>;

  private constructor(module: WebAssembly.Module) {
    this.wasm = new KernelInstance<KernelExports>(module, 'MvcKernels');
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): MvcKernels | null {
    return createKernels(MVC_KERNELS_WASM, (module) => new MvcKernels(module));
  }

  run(cage: MvcCageRun, points: Float64Array, W: Float64Array, S: Float64Array, flag: Uint8Array): void {
    const { vertices, values, vertexList, edgeEnds, faces, faceSigns, tol } = cage;
    const n = vertices.length / 3, nv = vertexList.length, ne = edgeEnds.length / 2, nf = faces.length / 6;
    const count = points.length / 3;
    if (count === 0 || nv === 0 || ne === 0 || nf === 0) throw new RangeError('MvcKernels: a run needs points, vertices, edges and faces');
    let at = 0;
    const take = (bytes: number) => { const p = at; at += align(bytes); return p; };
    const pVerts = take(24 * n), pValues = take(24 * n), pList = take(4 * nv), pEdges = take(8 * ne);
    const pFaces = take(24 * nf), pSigns = take(24 * nf), pVs = take(80 * n), pEs = take(96 * ne);
    const block = take(8 * BLOCK), pX = block, pY = take(8 * BLOCK), pZ = take(8 * BLOCK);
    const pW = take(8 * BLOCK), pSx = take(8 * BLOCK), pSy = take(8 * BLOCK), pSz = take(8 * BLOCK), pF = take(8 * BLOCK);
    if (at > WASM32_BYTES) throw new RangeError(`MvcKernels: a cage of ${n} vertices needs ${at} bytes, over the 4 GiB of wasm32`);
    this.wasm.grow(at);
    const buf = this.wasm.memory.buffer;
    new Float64Array(buf, pVerts, 3 * n).set(vertices);
    new Float64Array(buf, pValues, 3 * n).set(values);
    new Int32Array(buf, pList, nv).set(vertexList);
    new Int32Array(buf, pEdges, 2 * ne).set(edgeEnds);
    new Int32Array(buf, pFaces, 6 * nf).set(faces);
    new Float64Array(buf, pSigns, 3 * nf).set(faceSigns);
    const X = new Float64Array(buf, pX, BLOCK), Y = new Float64Array(buf, pY, BLOCK), Z = new Float64Array(buf, pZ, BLOCK);
    const oW = new Float64Array(buf, pW, BLOCK), oX = new Float64Array(buf, pSx, BLOCK), oY = new Float64Array(buf, pSy, BLOCK);
    const oZ = new Float64Array(buf, pSz, BLOCK), oF = new Float64Array(buf, pF, BLOCK);
    const run = this.wasm.exports.mvcRun;
    for (let first = 0; first < count; first += BLOCK) {
      const m = Math.min(BLOCK, count - first);
      for (let k = 0; k < m; k++) { const i = 3 * (first + k); X[k] = points[i]; Y[k] = points[i + 1]; Z[k] = points[i + 2]; }
      if (m % 2 === 1) { X[m] = X[m - 1]; Y[m] = Y[m - 1]; Z[m] = Z[m - 1]; } // the odd last point twice
      run((m + 1) >> 1, pX, pY, pZ, pW, pSx, pSy, pSz, pF, pVerts, pValues, pList, nv, pEdges, ne, pFaces, pSigns, nf, pVs, pEs, tol, MVC_FAST_SIN, MVC_FAST_DET);
      for (let k = 0; k < m; k++) {
        const i = first + k;
        W[i] = oW[k]; S[3 * i] = oX[k]; S[3 * i + 1] = oY[k]; S[3 * i + 2] = oZ[k]; flag[i] = oF[k] === 0 ? 0 : 1;
      }
    }
  }

  dispose(): void {
    this.wasm.dispose();
  }
}
