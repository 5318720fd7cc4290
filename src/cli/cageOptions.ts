// Parsers for the cage options of ffd deform and ffd cage (loaded with the program; the commands' work is in cageInputs.ts and cageCommand.ts).
import { InvalidArgumentError } from 'commander';
import { CAGE_COORDINATES, type CageCoordinates } from '../core/cage/cageCoordinates.js';
import { MAX_BOX_RESOLUTION } from '../core/cage/boxCage.js';

/** ffd cage --kind: the shapes it makes (a convex hull is not there yet). */
export const CAGE_KINDS = ['box'] as const;

/** --coordinates: mvc or green. */
export function parseCoordinates(text: string): CageCoordinates {
  if (!(CAGE_COORDINATES as readonly string[]).includes(text)) throw new InvalidArgumentError(`expected ${CAGE_COORDINATES.join(' or ')}`);
  return text as CageCoordinates;
}

/** --resolution: an integer from 1 to MAX_BOX_RESOLUTION. */
export function parseResolution(text: string): number {
  const n = /^\s*\d+\s*$/.test(text) ? Number(text) : NaN;
  if (!Number.isInteger(n) || n < 1 || n > MAX_BOX_RESOLUTION) throw new InvalidArgumentError(`expected an integer from 1 to ${MAX_BOX_RESOLUTION}`);
  return n;
}

/** --offset: a finite distance ≥ 0 in the model's units. */
export function parseOffset(text: string): number {
  const d = /^\s*[+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$/.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(d)) throw new InvalidArgumentError('expected a distance ≥ 0 such as 0.1');
  return d;
}
