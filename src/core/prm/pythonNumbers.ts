// Numbers as Python's int() and float() read them from text (what configparser's getint/getfloat and
// PyGeM's row parsing use), so a .prm PyGeM reads reads the same here: surrounding blanks allowed,
// `_` between digits (PEP 515), `+`/`-`, and for float "1.", ".5", "1e5", "inf", "nan".

const DIGITS = String.raw`\d(?:_?\d)*`;
const INT = new RegExp(`^[+-]?${DIGITS}$`);
const FLOAT = new RegExp(`^[+-]?(?:(?:${DIGITS})?\\.${DIGITS}|${DIGITS}\\.?)(?:[eE][+-]?${DIGITS})?$`);
const SPECIAL = /^[+-]?(?:inf|infinity|nan)$/i;

/** Python's int(text), or null where Python raises ValueError. */
export function pythonInt(text: string): number | null {
  const t = text.trim();
  return INT.test(t) ? Number(t.replace(/_/g, '')) : null;
}

/** Python's float(text) (±Infinity and NaN included), or null where Python raises ValueError. */
export function pythonFloat(text: string): number | null {
  const t = text.trim();
  if (FLOAT.test(t)) return Number(t.replace(/_/g, ''));
  if (!SPECIAL.test(t)) return null;
  if (/nan/i.test(t)) return NaN;
  return t.startsWith('-') ? -Infinity : Infinity;
}
