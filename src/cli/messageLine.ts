// The one line every error and warning becomes on stderr. A message can quote whatever a hostile
// file or argument holds (a URI of a million spaces, a name with newlines or terminal escapes), so
// this is linear in the text, puts it on one line, shows control characters instead of sending
// them, and caps the length.

/** Longest line a message becomes; a longer one keeps its start (the file) and its end (the cause). */
export const MESSAGE_LIMIT = 1000;

const LINE_BREAK = /[\n\r\v\f\u0085\u2028\u2029]/;
// C0 and C1 controls other than the whitespace handled above, and DEL
const CONTROL = /[\u0000-\u0008\u000e-\u001f\u007f-\u0084\u0086-\u009f]/g;

export function oneLine(text: string, limit = MESSAGE_LIMIT): string {
  // `\s+` matches each whitespace run once, from its start, without backtracking: linear
  // (the old /\s*\n\s*/ rescanned a run from every position in it: quadratic)
  const joined = text.replace(/\s+/g, (run) => (LINE_BREAK.test(run) ? ' ' : run));
  const shown = joined.replace(CONTROL, (c) => `\\x${c.charCodeAt(0).toString(16).padStart(2, '0')}`);
  return capped(shown, limit);
}

function capped(line: string, limit: number): string {
  if (line.length <= limit) return line;
  const note = (n: number): string => ` …(${n} characters left out)… `;
  const room = limit - note(line.length).length;
  let head = Math.ceil(room / 2), tail = line.length - Math.floor(room / 2);
  // never split a surrogate pair
  if (isLowSurrogate(line.charCodeAt(head))) head--;
  if (isLowSurrogate(line.charCodeAt(tail))) tail++;
  return line.slice(0, head) + note(tail - head) + line.slice(tail);
}

function isLowSurrogate(code: number): boolean {
  return code >= 0xdc00 && code <= 0xdfff;
}
