/** A GLSL float literal that parses to Math.fround(x) exactly (9 significant digits round-trip float32). */
export function glslFloat(x: number): string {
  const f = Math.fround(x);
  if (!Number.isFinite(f)) throw new RangeError(`glslFloat: ${x} is not a finite float32`);
  if (Number.isInteger(f) && Math.abs(f) < 1e9) return `${f}.0`;
  return f.toPrecision(9);
}

/** A GLSL int literal (the generator only ever emits small non-negative counts). */
export function glslInt(n: number): string {
  if (!Number.isInteger(n)) throw new RangeError(`glslInt: ${n} is not an integer`);
  return String(n);
}
