// The pairs file of `ffd match`: one constraint a line, `x y z x' y' z' [weight]` (a source point and
// its target) or `x y z [weight]` (a pin); `#` starts a comment; blank lines are skipped.
import { InputError } from './cliErrors.js';

export interface PointPair {
  /** 1-based line in the file, for messages. */
  line: number;
  source: [number, number, number];
  /** Null for a pin (the point stays where the input lattice puts it). */
  target: [number, number, number] | null;
  weight: number;
}

export function parsePointPairs(text: string, file: string): PointPair[] {
  const pairs: PointPair[] = [];
  text.split(/\r?\n/).forEach((raw, i) => {
    const line = i + 1, body = raw.replace(/#.*/, '').trim();
    if (body === '') return;
    const words = body.split(/[\s,]+/);
    const numbers = words.map((word) => {
      const value = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(word) ? Number(word) : NaN;
      if (!Number.isFinite(value)) throw new InputError(file, `line ${line}: "${word}" is not a finite number`);
      return value;
    });
    if (![3, 4, 6, 7].includes(numbers.length)) {
      throw new InputError(file, `line ${line}: expected "x y z x' y' z' [weight]" or "x y z [weight]" (a pin), got ${numbers.length} numbers`);
    }
    const pin = numbers.length <= 4;
    const weight = numbers.length === 4 || numbers.length === 7 ? numbers[numbers.length - 1] : 1;
    if (!(weight > 0)) throw new InputError(file, `line ${line}: the weight must be positive, got ${weight}`);
    pairs.push({
      line,
      source: [numbers[0], numbers[1], numbers[2]],
      target: pin ? null : [numbers[3], numbers[4], numbers[5]],
      weight,
    });
  });
  if (pairs.length === 0) throw new InputError(file, 'no point pairs (each line: x y z x\' y\' z\' [weight], or x y z to pin)');
  return pairs;
}
