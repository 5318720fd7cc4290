import type { BindWeights } from '../../core/index.js';
import { WEIGHT_CHUNK, type WeightsDoc } from '../document/weightsDoc.js';

/**
 * One model's live per-vertex weights (the deformer's vertex order), strength and invert. The brush
 * writes `values` in place and marks what it wrote (`touched`); `snapshot` makes the document's copy,
 * copying only the chunks written since the last snapshot and sharing the rest, so a stroke on a
 * 1M-vertex model records a few chunks, not 4 MB.
 */
export class ModelWeights {
  readonly values: Float32Array;
  strength = 1;
  invert = false;
  private chunks: (Float32Array | null)[];
  private last: WeightsDoc | null = null;

  constructor(values: Float32Array) {
    this.values = values;
    this.chunks = new Array<Float32Array | null>(Math.ceil(values.length / WEIGHT_CHUNK)).fill(null);
  }

  /** Every vertex at weight 1 (what a model without weights deforms like). */
  static ones(count: number): ModelWeights {
    return new ModelWeights(new Float32Array(count).fill(1));
  }

  get count(): number {
    return this.values.length;
  }

  /** The brush wrote vertex `v`: its chunk is copied at the next snapshot. */
  touched(v: number): void {
    this.chunks[(v / WEIGHT_CHUNK) | 0] = null;
  }

  /** The document's view of the weights (the same object while nothing changed). */
  snapshot(): WeightsDoc {
    const last = this.last;
    let same = !!last && last.strength === this.strength && last.invert === this.invert;
    for (let i = 0; i < this.chunks.length; i++) {
      if (this.chunks[i]) continue;
      this.chunks[i] = this.values.slice(i * WEIGHT_CHUNK, Math.min(this.count, (i + 1) * WEIGHT_CHUNK));
      same = false;
    }
    if (same && last) return last;
    this.last = { count: this.count, chunks: this.chunks as Float32Array[], strength: this.strength, invert: this.invert };
    this.chunks = [...this.chunks];
    return this.last;
  }

  /**
   * Shows a document's weights (undo, redo, restore); `undefined`: every weight 1, strength 1, no invert.
   * Returns the chunks whose values changed (their indices), or null when nothing did (no rebind needed).
   */
  adopt(doc: WeightsDoc | undefined): number[] | null {
    const current = this.snapshot();
    if (doc === current) return null;
    const changed: number[] = [];
    for (let i = 0; i < this.chunks.length; i++) {
      const from = doc?.chunks[i];
      if (from === current.chunks[i]) continue;
      const at = i * WEIGHT_CHUNK;
      if (from) this.values.set(from, at);
      else this.values.fill(1, at, Math.min(this.count, at + WEIGHT_CHUNK));
      this.chunks[i] = from ?? null;
      changed.push(i);
    }
    const strength = doc?.strength ?? 1, invert = doc?.invert ?? false;
    if (changed.length === 0 && strength === this.strength && invert === this.invert) { this.last = doc ?? null; return null; }
    this.strength = strength;
    this.invert = invert;
    this.last = doc ?? null;
    return changed;
  }

  /** What the binding takes (FfdBinding.bind's weights); undefined when every vertex would move fully. */
  bindOptions(): BindWeights | undefined {
    if (this.strength === 1 && !this.invert && this.values.every((w) => w === 1)) return undefined;
    return { weights: this.values, strength: this.strength, invertWeights: this.invert };
  }
}
