/**
 * Per-control-point axis locks: bit 1 = x, 2 = y, 4 = z (world axes). Locked coordinates keep their value
 * through every transform (modal, gizmo, drag, numeric, mirror, proportional): PointEditor puts them back. The serialised form is one
 * digit 0..7 per point ('' when nothing is locked), saved in the document so locks are part of undo.
 */
export type LockAxis = 0 | 1 | 2;

export function lockBit(axis: LockAxis): number {
  return 1 << axis;
}

/** '' for no locks, else one digit per point. */
export function encodeLocks(locks: Uint8Array): string {
  let any = false;
  for (let i = 0; i < locks.length; i++) if (locks[i]) { any = true; break; }
  if (!any) return '';
  let s = '';
  for (let i = 0; i < locks.length; i++) s += String(locks[i]! & 7);
  return s;
}

/** Locks for `count` points from `text` (missing or malformed text means no locks; extra digits ignored). */
export function decodeLocks(text: string | undefined, count: number): Uint8Array {
  const out = new Uint8Array(count);
  if (!text || text.length !== count || !/^[0-7]*$/.test(text)) return out;
  for (let i = 0; i < count; i++) out[i] = text.charCodeAt(i) - 48;
  return out;
}

/**
 * Sets (or clears, `on` false) the lock bit of `axis` on `indices`; returns a new array (the input is not
 * touched) or null when nothing changes.
 */
export function withLock(locks: Uint8Array, indices: readonly number[], axis: LockAxis, on: boolean): Uint8Array | null {
  const bit = lockBit(axis);
  const out = locks.slice();
  let changed = false;
  for (const i of indices) {
    if (i < 0 || i >= out.length) throw new RangeError(`lock: control point ${i} is out of range 0..${out.length - 1}`);
    const v = on ? out[i]! | bit : out[i]! & ~bit;
    if (v !== out[i]) { out[i] = v; changed = true; }
  }
  return changed ? out : null;
}

/** Whether every one of `indices` has `axis` locked (what a lock toggle shows). */
export function allLocked(locks: Uint8Array, indices: readonly number[], axis: LockAxis): boolean {
  const bit = lockBit(axis);
  return indices.length > 0 && indices.every((i) => (locks[i]! & bit) !== 0);
}
