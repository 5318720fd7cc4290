import { sameModel, type ModelRef } from '../document/document.js';

/** One object of a scene as the pins see it: which model it is and its rest bounds (root space). */
export interface PinObject {
  readonly id: string;
  readonly ref: ModelRef;
  /** [minX, minY, minZ, maxX, maxY, maxZ] of its rest vertices; empty: ±Infinity. */
  readonly box: readonly number[];
}

/** The rest bounds of vertices [first, end) of `rest` (xyz). */
export function restBox(rest: ArrayLike<number>, first: number, end: number): number[] {
  const box = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
  for (let i = 3 * first; i < 3 * end; i += 3) {
    for (let c = 0; c < 3; c++) {
      const v = rest[i + c]!;
      if (v < box[c]!) box[c] = v;
      if (v > box[c + 3]!) box[c + 3] = v;
    }
  }
  return box;
}

function inside(p: readonly number[], box: readonly number[]): boolean {
  // a pin is a point of a rest triangle (barycentric): inside its vertices' box up to rounding
  const slack = 1e-6 * Math.max(box[3]! - box[0]!, box[4]! - box[1]!, box[5]! - box[2]!, 1e-30);
  return [0, 1, 2].every((c) => p[c]! >= box[c]! - slack && p[c]! <= box[c + 3]! + slack);
}

/**
 * The pins (flat rest xyz) that stay when the scene's objects change from `before` to `after`. An object
 * is gone when `after` has no object of its id and model. Every object gone (another scene): none stay.
 * Otherwise a pin goes when it lies on a gone object (in its rest box) and on no object of `after`: a pin
 * on an object that stays (or on one added) stays.
 */
export function pinsKept(pins: readonly number[], before: readonly PinObject[], after: readonly PinObject[]): number[] {
  const gone = before.filter((b) => !after.some((a) => a.id === b.id && sameModel(a.ref, b.ref)));
  if (gone.length === 0) return [...pins];
  if (gone.length === before.length) return [];
  const out: number[] = [];
  for (let i = 0; i + 2 < pins.length; i += 3) {
    const p = [pins[i]!, pins[i + 1]!, pins[i + 2]!];
    if (gone.some((g) => inside(p, g.box)) && !after.some((a) => inside(p, a.box))) continue;
    out.push(...p);
  }
  return out;
}
