import { FfdBinding, type BindWeights, type DeformTarget, type Lattice } from '../../core/index.js';
import type { BindHints, DeformBackend, DeformBinding } from '../../three/DeformBackend.js';

/**
 * Blender's modifier stack of Lattice modifiers on the CPU: an object bound to lattices [A, B, ...] is
 * deformed by A, then B deforms A's output, and so on. Simplest correct design: the first lattice's binding
 * is kept (its rest points do not move), every later one is bound afresh to the previous output and
 * evaluated in full on each step (its input moved). Normals go through each stage (cof J of each, so the
 * composed normal is cof(J_B·J_A)·n renormalised); det J multiplies (the chain rule). The model's weights
 * apply at every stage. An empty stack leaves the object at rest.
 */
export interface StackHints extends BindHints {
  /** This mesh's lattices, first to last, read on every evaluation (the live ones). */
  stack: () => readonly Lattice[];
}

export class StackBinding implements DeformBinding {
  readonly count: number;
  private first: { lattice: Lattice; binding: FfdBinding } | null = null;
  /** Ping-pong buffers between stages (made when a stack has two or more lattices). */
  private stages: DeformTarget[] = [];
  private disposed = false;

  constructor(private readonly stack: () => readonly Lattice[], private readonly rest: Float32Array,
    private readonly restNormals: Float32Array | undefined, private readonly weights: BindWeights | undefined) {
    this.count = rest.length / 3;
  }

  evaluate(_told: Lattice, target: DeformTarget): void {
    if (this.disposed) throw new Error('DeformBinding used after dispose()');
    const lattices = this.stack();
    if (lattices.length === 0) { this.rest3(target); return; }
    let input: DeformTarget = { positions: this.rest, normals: this.restNormals };
    const det = target.detJ;
    for (const [k, lattice] of lattices.entries()) {
      const last = k === lattices.length - 1;
      const out = last ? target : this.stage(k % 2, !!det);
      const binding = k === 0 ? this.firstFor(lattice) : FfdBinding.bind(lattice, input.positions, input.normals, this.weights);
      binding.evaluate(lattice, out);
      if (k > 0) binding.dispose();
      if (det && k > 0) { const prev = input.detJ!; const d = out.detJ!; for (let i = 0; i < this.count; i++) d[i]! *= prev[i]!; }
      input = out;
    }
  }

  /** Moved control points of `told`: a stack that holds it evaluates again; one that does not stays. */
  update(told: Lattice, _changed: ArrayLike<number>, target: DeformTarget): void {
    if (this.stack().includes(told)) this.evaluate(told, target);
  }

  sync(told: Lattice, target: DeformTarget): number {
    this.evaluate(told, target);
    return told.count;
  }

  dispose(): void {
    this.first?.binding.dispose();
    this.first = null;
    this.disposed = true;
  }

  private firstFor(lattice: Lattice): FfdBinding {
    if (!this.first || !this.first.binding.fits(lattice)) {
      this.first?.binding.dispose();
      this.first = { lattice, binding: FfdBinding.bind(lattice, this.rest, this.restNormals, this.weights) };
    }
    return this.first.binding;
  }

  private stage(i: number, det: boolean): DeformTarget {
    const n = this.count;
    this.stages[i] ??= { positions: new Float32Array(3 * n), normals: this.restNormals ? new Float32Array(3 * n) : undefined };
    const s = this.stages[i]!;
    if (det) s.detJ ??= new Float32Array(n);
    else s.detJ = undefined;
    return s;
  }

  private rest3(target: DeformTarget): void {
    target.positions.set(this.rest);
    if (target.normals && this.restNormals) target.normals.set(this.restNormals);
    target.detJ?.fill(1);
  }
}

/**
 * The CPU backend with stacks: a mesh bound with StackHints whose stack is exactly the lattice it is bound
 * to takes `inner`'s binding (the incremental drag path, as with one lattice); any other stack (none,
 * another lattice, several) takes a StackBinding. Without StackHints it is `inner`.
 */
export class StackBackend implements DeformBackend {
  readonly name: string;
  constructor(readonly inner: DeformBackend) { this.name = inner.name; }

  bind(lattice: Lattice, restPositions: ArrayLike<number>, restNormals?: ArrayLike<number>, hints?: BindHints, weights?: BindWeights): DeformBinding {
    const stack = (hints as Partial<StackHints> | undefined)?.stack;
    const lattices = stack?.();
    if (!stack || (lattices!.length === 1 && lattices![0] === lattice)) return this.inner.bind(lattice, restPositions, restNormals, hints, weights);
    return new StackBinding(stack, Float32Array.from(restPositions), restNormals ? Float32Array.from(restNormals) : undefined, weights);
  }
}
