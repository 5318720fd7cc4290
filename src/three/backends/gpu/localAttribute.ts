import { FfdError, localCoordinates, type Lattice } from '../../../core/index.js';
import { FieldEvaluator } from '../../../core/fieldEvaluator.js';
import { STILL_SENTINEL } from './deformGlsl.js';

/** Points converted per pass through the float64 scratch (keeps a 10M-vertex bind at a few MB extra). */
const CHUNK = 65536;

/** The float32 next to f towards −∞ (f a finite float32). Rare (a nudge), so it may allocate. */
function nextDown(f: number): number {
  if (f === 0) return -Math.pow(2, -149);
  const bits = new Float32Array([f]);
  const word = new Int32Array(bits.buffer);
  word[0] += f > 0 ? -1 : 1;
  return bits[0];
}

/** Smallest normal float32: GPUs may flush subnormals to zero, which would lose a sign. */
const TINY = Math.pow(2, -126);
/** 1 + ulp(1) in float32: the smallest float32 the shader sees as "s > 1". */
const ABOVE_ONE = 1 + Math.pow(2, -23);

/**
 * One Bernstein coordinate as float32 so that the shader's tests (s < 0, s > 1) give the core's float64
 * answer: rounding can make 1 + 1e-12 into 1 (then the core clamps and zeroes the derivative but the
 * shader would not) and can flush tiny negatives to zero.
 */
export function encodeBernstein(s: number): number {
  let f = Math.fround(s);
  if (s < 0 && f > -TINY) f = -TINY;
  else if (s > 1 && f <= 1) f = ABOVE_ONE;
  return f;
}

/**
 * One local-basis coordinate x = s·(n−1) (the core's float64 product) as float32 with ⌊f⌋ = ⌊x⌋: the
 * cell decides the nodes and, on linear axes, the derivative, so it must not change by rounding.
 */
export function encodeLocal(s: number, last: number): number {
  const x = s * last;
  const cell = Math.floor(x);
  let f = Math.fround(x);
  if (Math.floor(f) > cell) f = nextDown(f);
  if (cell === -1 && f > -TINY) f = -TINY;
  return f;
}

/**
 * The per-vertex attribute of the GPU backend: the local coordinates of each rest point, computed once by
 * the core (localCoordinates, the binding's own arithmetic) and encoded per axis for the shader (s on
 * Bernstein axes, s·(n−1) on local ones, t·n on a full turn's periodic angular axis, see the encoders; a
 * cylinder's or sphere's (s,t,u) are the core's shaped ones, shapedLocal); points the lattice leaves alone (keep mode,
 * the core's FieldEvaluator.moves) get STILL_SENTINEL, so the shader never has to redo the face test in
 * float32. `out` holds 3 floats per point.
 */
export function encodeLocalCoordinates(out: Float32Array, lattice: Lattice, positions: ArrayLike<number>): Float32Array {
  if (positions.length % 3 !== 0) throw new FfdError(`positions: length ${positions.length} is not a multiple of 3`);
  if (out.length !== positions.length) throw new FfdError(`out: expected ${positions.length} floats, got ${out.length}`);
  const count = positions.length / 3;
  const field = new FieldEvaluator(lattice);
  const kinds = lattice.basis;
  // n − 1, or n on a periodic angular axis (x = t·n)
  const lasts = field.bases.map((b) => b.scale);
  const scratch = new Float64Array(3 * Math.min(CHUNK, Math.max(count, 1)));
  for (let first = 0; first < count; first += CHUNK) {
    const n = Math.min(CHUNK, count - first);
    const chunk = n === CHUNK ? scratch : scratch.subarray(0, 3 * n);
    const local = field.shaped ? shapedCoordinates(chunk, field, positions, first) : localCoordinates(chunk, lattice.frame, positions, first);
    for (let p = 0; p < n; p++) {
      const o = 3 * (first + p);
      const s = local[3 * p], t = local[3 * p + 1], u = local[3 * p + 2];
      if (!Number.isFinite(s) || !Number.isFinite(t) || !Number.isFinite(u)) throw new FfdError(`positions: point ${first + p} has a non-finite coordinate`);
      if (!field.moves(s, t, u)) {
        out[o] = STILL_SENTINEL; out[o + 1] = STILL_SENTINEL; out[o + 2] = STILL_SENTINEL;
        continue;
      }
      for (let a = 0; a < 3; a++) {
        const v = local[3 * p + a];
        out[o + a] = kinds[a] === 'bernstein' ? encodeBernstein(v) : encodeLocal(v, lasts[a]);
      }
    }
  }
  return out;
}

/** A cylinder's or sphere's (s,t,u) of points first.. into out, as the core's binding computes them (bindPoints). */
function shapedCoordinates(out: Float64Array, field: FieldEvaluator, positions: ArrayLike<number>, first: number): Float64Array {
  for (let p = 0; p < out.length / 3; p++) {
    const q = 3 * (first + p);
    // Number(): the binding widens float32 points the same way (Float64Array.from)
    field.shapedPoint(Number(positions[q]), Number(positions[q + 1]), Number(positions[q + 2]), out, 3 * p, null, 0);
  }
  return out;
}
