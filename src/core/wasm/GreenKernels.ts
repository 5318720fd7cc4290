/**
 * WebAssembly SIMD implementation of the fast Green kernel (contract: greenLayout.ts; kernel:
 * greenKernels.wat, f64x2, two points a pass). The points go through the module's memory in blocks
 * (their coordinates apart, x y z), so the memory stays small whatever the point count.
 * `GreenKernels.create()` returns null where WebAssembly SIMD is unavailable; kernels.ts then hands
 * out the plain-JS twin (greenTwin.ts).
 */
import { createKernels, KernelInstance, WASM32_BYTES } from './kernelInstance.js';
import { GREEN_FACE_STRIDE, type GreenCageRun, type GreenKernel } from './greenLayout.js';
import { GREEN_KERNELS_WASM } from './greenKernelsBinary.js';

/** Points per block (even: the kernel takes pairs). */
const BLOCK = 4096;

interface KernelExports {
  greenRun(pairs: number, px: number, py: number, pz: number, T: number, Sx: number, Sy: number, Sz: number, F: number,
    verts: number, values: number, n: number, edges: number, edgeDir: number, ne: number, faces: number, faceData: number, nf: number,
    vs: number, es: number, near: number): void;
}

const align = (bytes: number) => Math.ceil(bytes / 16) * 16;

export class GreenKernels implements GreenKernel {
  private readonly wasm: KernelInstance<KernelExports>;

  private constructor(module: WebAssembly.Module) {
    this.wasm = new KernelInstance<KernelExports>(module, 'GreenKernels');
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): GreenKernels | null {
    return createKernels(GREEN_KERNELS_WASM, (module) => new GreenKernels(module));
  }

  run(cage: GreenCageRun, points: Float64Array, T: Float64Array, S: Float64Array, flag: Uint8Array): void {
    const { vertices, values, edgeEnds, edgeDir, faces, faceData, near } = cage;
    const n = vertices.length / 3, ne = edgeEnds.length / 2, nf = faces.length / 6;
    const count = points.length / 3;
    if (count === 0 || n === 0 || ne === 0 || nf === 0) throw new RangeError('GreenKernels: a run needs points, vertices, edges and faces');
    let at = 0;
    const take = (bytes: number) => { const p = at; at += align(bytes); return p; };
    const pVerts = take(24 * n), pValues = take(24 * n), pEdges = take(8 * ne), pDir = take(24 * ne);
    const pFaces = take(24 * nf), pData = take(8 * GREEN_FACE_STRIDE * nf), pVs = take(64 * n), pEs = take(16 * ne);
    const pX = take(8 * BLOCK), pY = take(8 * BLOCK), pZ = take(8 * BLOCK);
    const pT = take(8 * BLOCK), pSx = take(8 * BLOCK), pSy = take(8 * BLOCK), pSz = take(8 * BLOCK), pF = take(8 * BLOCK);
    if (at > WASM32_BYTES) throw new RangeError(`GreenKernels: a cage of ${n} vertices needs ${at} bytes, over the 4 GiB of wasm32`);
    this.wasm.grow(at);
    const buf = this.wasm.memory.buffer;
    new Float64Array(buf, pVerts, 3 * n).set(vertices);
    new Float64Array(buf, pValues, 3 * n).set(values);
    new Int32Array(buf, pEdges, 2 * ne).set(edgeEnds);
    new Float64Array(buf, pDir, 3 * ne).set(edgeDir);
    new Int32Array(buf, pFaces, 6 * nf).set(faces);
    new Float64Array(buf, pData, GREEN_FACE_STRIDE * nf).set(faceData);
    const X = new Float64Array(buf, pX, BLOCK), Y = new Float64Array(buf, pY, BLOCK), Z = new Float64Array(buf, pZ, BLOCK);
    const oT = new Float64Array(buf, pT, BLOCK), oX = new Float64Array(buf, pSx, BLOCK), oY = new Float64Array(buf, pSy, BLOCK);
    const oZ = new Float64Array(buf, pSz, BLOCK), oF = new Float64Array(buf, pF, BLOCK);
    const run = this.wasm.exports.greenRun;
    for (let first = 0; first < count; first += BLOCK) {
      const m = Math.min(BLOCK, count - first);
      for (let k = 0; k < m; k++) { const i = 3 * (first + k); X[k] = points[i]; Y[k] = points[i + 1]; Z[k] = points[i + 2]; }
      if (m % 2 === 1) { X[m] = X[m - 1]; Y[m] = Y[m - 1]; Z[m] = Z[m - 1]; } // the odd last point twice
      run((m + 1) >> 1, pX, pY, pZ, pT, pSx, pSy, pSz, pF, pVerts, pValues, n, pEdges, pDir, ne, pFaces, pData, nf, pVs, pEs, near);
      for (let k = 0; k < m; k++) {
        const i = first + k;
        // the flag lane is a mask (all ones: a NaN) or zero
        T[i] = oT[k]; S[3 * i] = oX[k]; S[3 * i + 1] = oY[k]; S[3 * i + 2] = oZ[k]; flag[i] = oF[k] === 0 ? 0 : 1;
      }
    }
  }

  dispose(): void {
    this.wasm.dispose();
  }
}
