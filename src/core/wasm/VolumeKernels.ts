/**
 * WebAssembly SIMD implementation of the volume-gradient scatter (layout and contract: volumeLayout.ts;
 * kernel: volumeKernels.wat, f64x2, fixed-width SIMD only). `VolumeKernels.create()` returns null where
 * WebAssembly SIMD is unavailable; kernels.ts then hands out the plain-JS twin.
 */
import { createKernels, KernelInstance, WASM32_BYTES } from './kernelInstance.js';
import { checkRun, type VolumeScatter } from './volumeLayout.js';
import { VOLUME_KERNELS_WASM } from './volumeKernelsBinary.js';

const EMPTY = new Float64Array(0);

interface KernelExports {
  scatterRun(n: number, w: number, g: number, mx: number, my: number, mz: number, acc: number): void;
}

export class VolumeKernels implements VolumeScatter {
  weights = EMPTY; grad = EMPTY; acc = EMPTY;
  private readonly wasm: KernelInstance<KernelExports>;
  private vertices = 0; private perVertex = 0; private nodes = 0;
  private pw = 0; private pg = 0; private pacc = 0;

  private constructor(module: WebAssembly.Module) {
    this.wasm = new KernelInstance<KernelExports>(module, 'VolumeKernels');
  }

  /** A new instance (own memory), or null where WebAssembly or its SIMD is unavailable. */
  static create(): VolumeKernels | null {
    return createKernels(VOLUME_KERNELS_WASM, (module) => new VolumeKernels(module));
  }

  reserve(vertices: number, perVertex: number, nodes: number): this {
    // grad and acc first: 16-byte aligned for the v128 loads whatever the weights' length
    const pg = 0, pacc = pg + 32 * vertices, pw = pacc + 32 * nodes, end = pw + 8 * vertices * perVertex;
    if (end > WASM32_BYTES) throw new RangeError(`VolumeKernels: ${vertices} vertices need ${end} bytes, over the 4 GiB of wasm32`);
    this.wasm.grow(end);
    const buf = this.wasm.memory.buffer;
    new Uint8Array(buf, 0, end).fill(0);
    this.vertices = vertices; this.perVertex = perVertex; this.nodes = nodes;
    this.pw = pw; this.pg = pg; this.pacc = pacc;
    this.grad = new Float64Array(buf, pg, 4 * vertices);
    this.acc = new Float64Array(buf, pacc, 4 * nodes);
    this.weights = new Float64Array(buf, pw, vertices * perVertex);
    return this;
  }

  scatterRun(first: number, n: number, mx: number, my: number, mz: number): void {
    checkRun(this.vertices, this.perVertex, this.nodes, first, n, mx, my, mz);
    this.wasm.exports.scatterRun(n, this.pw + 8 * first * this.perVertex, this.pg + 32 * first, mx, my, mz, this.pacc);
  }

  dispose(): void {
    this.wasm.dispose();
    this.weights = this.grad = this.acc = EMPTY;
    this.vertices = this.perVertex = this.nodes = 0;
  }
}
