/**
 * The memory plumbing the wasm kernel classes (TensorKernels, DragKernels) share: one instance of a
 * committed module (base64, see decodeBase64.ts) with a memory of its own, grown by pages, dropped on dispose.
 */
import { decodeBase64 } from './decodeBase64.js';

const PAGE = 65536;

/** The most bytes a kernel class lays out in one memory: wasm32 addresses 4 GiB, less a page of slack. */
export const WASM32_BYTES = 0xffff_0000;

/**
 * `make(module)` for the module in `base64`, or null where WebAssembly or its SIMD is unavailable (or the
 * platform refuses the module or its memory): the callers fall back to their plain-JS twins (kernels.ts).
 */
export function createKernels<T>(base64: string, make: (module: WebAssembly.Module) => T): T | null {
  if (typeof WebAssembly !== 'object' || typeof WebAssembly.validate !== 'function') return null;
  try {
    const bytes = decodeBase64(base64);
    if (!WebAssembly.validate(bytes)) return null;
    return make(new WebAssembly.Module(bytes));
  } catch {
    return null;
  }
}

/** An instance of a kernel module over its own memory (imported as env.memory); `owner` names it in errors. */
export class KernelInstance<E> {
  private live: { memory: WebAssembly.Memory; exports: E } | null;

  constructor(module: WebAssembly.Module, private readonly owner: string) {
    const memory = new WebAssembly.Memory({ initial: 1 });
    const instance = new WebAssembly.Instance(module, { env: { memory } });
    this.live = { memory, exports: instance.exports as unknown as E };
  }

  get memory(): WebAssembly.Memory {
    if (!this.live) throw new RangeError(`${this.owner}: used after dispose()`);
    return this.live.memory;
  }

  get exports(): E {
    if (!this.live) throw new RangeError(`${this.owner}: used after dispose()`);
    return this.live.exports;
  }

  /** Grows the memory to hold at least `bytes` (it never shrinks); views over the old buffer detach. */
  grow(bytes: number): void {
    const pages = Math.ceil(bytes / PAGE);
    const have = this.memory.buffer.byteLength / PAGE;
    if (pages > have) this.memory.grow(pages - have);
  }

  /** Drops the memory and the instance (the garbage collector frees them). */
  dispose(): void {
    this.live = null;
  }
}
