// The weight brush's arithmetic, without three.js: falloff curves, the five modes and one stroke's state.

export type BrushMode = 'add' | 'subtract' | 'set' | 'smooth' | 'blur';
export const BRUSH_MODES: readonly BrushMode[] = ['add', 'subtract', 'set', 'smooth', 'blur'];
export type BrushCurve = 'smooth' | 'linear' | 'sharp' | 'root' | 'constant';
export const BRUSH_CURVES: readonly BrushCurve[] = ['smooth', 'linear', 'sharp', 'root', 'constant'];

export interface BrushSettings {
  mode: BrushMode;
  /** Screen radius in CSS px (F resizes it). */
  radius: number;
  /** 0..1: the most one stroke changes a weight (add / subtract / set), or the blend per dab (smooth / blur). */
  strength: number;
  /** The weight `set` paints towards. */
  weight: number;
  curve: BrushCurve;
}

export const DEFAULT_BRUSH: BrushSettings = { mode: 'subtract', radius: 50, strength: 0.5, weight: 0, curve: 'smooth' };

/** The brush's falloff at `t` = distance / radius in [0, 1]: 1 at the centre, 0 at the rim (but `constant`). */
export function falloff(curve: BrushCurve, t: number): number {
  if (!(t < 1)) return 0;
  const u = 1 - Math.max(0, t);
  switch (curve) {
    case 'smooth': return u * u * (3 - 2 * u); // C¹ at both ends, as Blender's "Smooth"
    case 'linear': return u;
    case 'sharp': return u * u;
    case 'root': return Math.sqrt(u);
    case 'constant': return 1;
  }
}

/** Ctrl held: add and subtract swap, `set` paints 1 − weight; smooth and blur are their own opposite. */
export function effectiveMode(mode: BrushMode, inverted: boolean): { mode: BrushMode; weight?: (w: number) => number } {
  if (!inverted) return { mode };
  if (mode === 'add') return { mode: 'subtract' };
  if (mode === 'subtract') return { mode: 'add' };
  if (mode === 'set') return { mode, weight: (w) => 1 - w };
  return { mode };
}

/** The vertices one dab covers: `vertex[i]` at distance `distance[i]` / radius = `t[i]`. */
export interface DabHits {
  count: number;
  vertex: Int32Array;
  t: Float32Array;
}

/** Per-vertex 1-ring neighbours (CSR), for `smooth`. */
export interface Neighbours {
  start: Uint32Array;
  list: Uint32Array;
}

/**
 * One stroke over `values`. Add, subtract and set follow Blender's non-accumulating stroke: each vertex
 * remembers its weight when the stroke first reached it and the strongest brush value a that reached it
 * since, and shows start ± a (clamped to [0, 1]) or start + a·(target − start), so going over the same
 * spot again in one stroke does not add up past the strength. Smooth moves each weight towards its mesh
 * neighbours' mean, blur towards the mean under the brush, by a per dab. `written` lists every vertex the
 * stroke changed (for undo and the upload).
 */
export class Stroke {
  private readonly start: Float32Array;
  private readonly alpha: Float32Array;
  private readonly seen: Uint8Array;
  readonly written: number[] = [];
  private scratch = new Float32Array(0);

  constructor(private readonly values: Float32Array) {
    this.start = new Float32Array(values.length);
    this.alpha = new Float32Array(values.length);
    this.seen = new Uint8Array(values.length);
  }

  /** Applies one dab; `wrote(v)` for each vertex whose weight it changed. */
  dab(hits: DabHits, brush: BrushSettings, inverted: boolean, neighbours: Neighbours | null, wrote: (v: number) => void): void {
    const { mode, weight } = effectiveMode(brush.mode, inverted);
    const target = weight ? weight(brush.weight) : brush.weight;
    const values = this.values;
    const s = Math.min(1, Math.max(0, brush.strength));
    if (mode === 'smooth' || mode === 'blur') {
      if (this.scratch.length < hits.count) this.scratch = new Float32Array(hits.count);
      const next = this.scratch;
      let mean = 0, total = 0;
      if (mode === 'blur') {
        for (let i = 0; i < hits.count; i++) {
          const f = falloff(brush.curve, hits.t[i]!);
          mean += f * values[hits.vertex[i]!]!; total += f;
        }
        mean = total > 0 ? mean / total : 0;
      }
      for (let i = 0; i < hits.count; i++) {
        const v = hits.vertex[i]!, w = values[v]!;
        let towards = mean;
        if (mode === 'smooth') {
          if (!neighbours || neighbours.start[v + 1] === neighbours.start[v]) { next[i] = w; continue; }
          let sum = 0;
          for (let k = neighbours.start[v]!; k < neighbours.start[v + 1]!; k++) sum += values[neighbours.list[k]!]!;
          towards = sum / (neighbours.start[v + 1]! - neighbours.start[v]!);
        }
        next[i] = w + s * falloff(brush.curve, hits.t[i]!) * (towards - w);
      }
      for (let i = 0; i < hits.count; i++) this.write(hits.vertex[i]!, next[i]!, wrote);
      return;
    }
    for (let i = 0; i < hits.count; i++) {
      const v = hits.vertex[i]!;
      const a = s * falloff(brush.curve, hits.t[i]!);
      if (!this.seen[v]) { this.seen[v] = 1; this.start[v] = values[v]!; this.alpha[v] = 0; }
      if (a <= this.alpha[v]!) continue;
      this.alpha[v] = a;
      const w0 = this.start[v]!;
      const w = mode === 'add' ? Math.min(1, w0 + a) : mode === 'subtract' ? Math.max(0, w0 - a) : w0 + a * (target - w0);
      this.write(v, w, wrote);
    }
  }

  private write(v: number, w: number, wrote: (v: number) => void): void {
    const values = this.values;
    const clamped = Math.min(1, Math.max(0, w));
    const before = values[v]!;
    values[v] = clamped;
    if (values[v] === before) return;
    if (this.seen[v] !== 2) { this.seen[v] = 2; this.written.push(v); }
    wrote(v);
  }
}

/** The 1-ring of every vertex from a triangle index (each neighbour listed once). */
export function vertexNeighbours(index: ArrayLike<number>, vertexCount: number): Neighbours {
  const degree = new Uint32Array(vertexCount + 1);
  for (let i = 0; i < index.length; i++) degree[index[i]!]! += 2;
  const start = new Uint32Array(vertexCount + 1);
  for (let v = 0; v < vertexCount; v++) start[v + 1] = start[v]! + degree[v]!;
  const fill = start.slice(0, vertexCount);
  const raw = new Uint32Array(start[vertexCount]!);
  for (let t = 0; t + 2 < index.length; t += 3) {
    const a = index[t]!, b = index[t + 1]!, c = index[t + 2]!;
    raw[fill[a]!++] = b; raw[fill[a]!++] = c;
    raw[fill[b]!++] = a; raw[fill[b]!++] = c;
    raw[fill[c]!++] = a; raw[fill[c]!++] = b;
  }
  // drop repeats per vertex (an inner vertex meets each neighbour from two triangles)
  const outStart = new Uint32Array(vertexCount + 1);
  const list = new Uint32Array(raw.length);
  let n = 0;
  for (let v = 0; v < vertexCount; v++) {
    outStart[v] = n;
    const from = n;
    for (let k = start[v]!; k < fill[v]!; k++) {
      const u = raw[k]!;
      let dup = false;
      for (let j = from; j < n; j++) if (list[j] === u) { dup = true; break; }
      if (!dup) list[n++] = u;
    }
  }
  outStart[vertexCount] = n;
  return { start: outStart, list: list.slice(0, n) };
}
