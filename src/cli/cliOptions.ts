// Parsers for option values; they throw commander's InvalidArgumentError so bad values are usage
// errors (exit 2) with commander's "option '--x <v>' argument 'y' is invalid." prefix.
import { InvalidArgumentError } from 'commander';
import { BASIS_KINDS, MAX_COUNT, MIN_COUNT, type BasisKind, type Vec3 } from '../core/types.js';

/** `n` (all three axes) or `nx,ny,nz`, each an integer MIN_COUNT..MAX_COUNT. */
export function parseCounts(text: string): Vec3 {
  const parts = text.split(',');
  if (parts.length !== 1 && parts.length !== 3) {
    throw new InvalidArgumentError(`expected nx,ny,nz (or one count for all three axes)`);
  }
  const counts = parts.map((part) => {
    const n = /^\s*\d+\s*$/.test(part) ? Number(part) : NaN;
    if (!Number.isInteger(n) || n < MIN_COUNT || n > MAX_COUNT) {
      throw new InvalidArgumentError(`each count must be an integer from ${MIN_COUNT} to ${MAX_COUNT}, got "${part}"`);
    }
    return n;
  });
  return (counts.length === 1 ? [counts[0], counts[0], counts[0]] : counts) as Vec3;
}

/** One basis for all axes or three comma-separated. */
export function parseBasis(text: string): BasisKind | [BasisKind, BasisKind, BasisKind] {
  const parts = text.split(',').map((part) => part.trim());
  if (parts.length !== 1 && parts.length !== 3) {
    throw new InvalidArgumentError('expected one basis or three comma-separated');
  }
  for (const part of parts) {
    if (!(BASIS_KINDS as readonly string[]).includes(part)) {
      throw new InvalidArgumentError(`unknown basis "${part}" (expected ${BASIS_KINDS.join(', ')})`);
    }
  }
  return parts.length === 1 ? (parts[0] as BasisKind) : (parts as [BasisKind, BasisKind, BasisKind]);
}

/** A finite, non-negative fraction. */
export function parsePadding(text: string): number {
  const value = /^\s*[+]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\s*$/i.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(value)) throw new InvalidArgumentError('expected a non-negative number such as 0.05');
  return value;
}

/** A finite, non-negative number (ffd match's Tikhonov damping). */
export function parseDamping(text: string): number {
  const value = /^\s*[+]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?\s*$/i.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(value)) throw new InvalidArgumentError('expected a non-negative number such as 0.001');
  return value;
}
