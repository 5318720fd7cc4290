// A cursor over whitespace-separated tokens of a text, tracking line numbers, allocating nothing
// until a token's text is asked for. Used by every text format so that token spans can later be
// patched in place (see textPatch.ts, bytePatch.ts).
//
// It scans bytes: a file's bytes directly (no string, so an OBJ over V8's ~512 MB string limit
// works), or a string's latin1 bytes (one byte per code unit, so spans index the string too).
import { parseCountBytes, parseDecimalBytes } from './decimalBytes.js';
import { bytesToLatin1, latin1ToBytes } from './latin1.js';

/** Bytes skipLine looks at itself before it asks indexOf. */
const NEAR_LINE_END = 32;

/** Bytes decoded at a time for token(). */
const WINDOW = 1 << 16;

const SPACE = 0x20, TAB = 0x09, CR = 0x0d, LF = 0x0a, HASH = 0x23, COMMA = 0x2c, FF = 0x0c, VT = 0x0b;

export interface ScannerOptions {
  /** '#' at the start of a token comments out the rest of the line (OBJ, XYZ). */
  hashComments?: boolean;
  /** ',' separates tokens like whitespace (XYZ). */
  commaSeparates?: boolean;
  /** Where to start scanning (PLY bodies start after the header). */
  start?: number;
  /** Line number of the line `start` is on. */
  line?: number;
}

export class TokenScanner {
  /** Span of the current token: text.slice(start, end). */
  start = 0;
  end = 0;
  /** 1-based line of the current token (or of the cursor, after a failed read). */
  line: number;
  private pos: number;
  private window = '';
  private windowStart = 0;
  private readonly hashComments: boolean;
  private readonly commaSeparates: boolean;

  /** The bytes scanned (a string source is converted to its latin1 bytes). */
  readonly bytes: Uint8Array;

  constructor(source: string | Uint8Array, options: ScannerOptions = {}) {
    this.bytes = typeof source === 'string' ? latin1ToBytes(source) : source;
    this.pos = options.start ?? 0;
    this.line = options.line ?? 1;
    this.hashComments = options.hashComments ?? false;
    this.commaSeparates = options.commaSeparates ?? false;
  }

  private isSeparator(c: number): boolean {
    return c === SPACE || c === TAB || c === CR || c === FF || c === VT || (this.commaSeparates && c === COMMA);
  }

  /** Next token on the current line; false at the end of the line, a comment, or the text. */
  nextInLine(): boolean {
    const text = this.bytes;
    let p = this.pos;
    while (p < text.length && this.isSeparator(text[p])) p++;
    this.pos = p;
    if (p >= text.length) return false;
    const c = text[p];
    if (c === LF || (this.hashComments && c === HASH)) return false;
    let e = p + 1;
    while (e < text.length) {
      const d = text[e];
      if (d === LF || this.isSeparator(d)) break;
      e++;
    }
    this.start = p;
    this.end = e;
    this.pos = e;
    return true;
  }

  /**
   * Whether `byte` occurs between the cursor and the end of its line (comments included), without
   * moving: lets a reader pass over a line it has nothing to read from in one loop over its bytes.
   */
  restOfLineHas(byte: number): boolean {
    const text = this.bytes;
    for (let p = this.pos; p < text.length; p++) {
      const c = text[p];
      if (c === byte) return true;
      if (c === LF) return false;
    }
    return false;
  }

  /** Moves past the end of the current line; false when there is no next line. */
  skipLine(): boolean {
    // readers call this with the cursor near the end of a short line: a few bytes looked at here
    // cost less than the native indexOf call, which takes over for long lines
    const text = this.bytes, near = Math.min(text.length, this.pos + NEAR_LINE_END);
    for (let p = this.pos; p < near; p++) {
      if (text[p] === LF) {
        this.pos = p + 1;
        this.line++;
        return true;
      }
    }
    const i = near < text.length ? text.indexOf(LF, near) : -1;
    if (i < 0) {
      this.pos = this.bytes.length;
      return false;
    }
    this.pos = i + 1;
    this.line++;
    return true;
  }

  /** Next token anywhere after the cursor, crossing lines (and skipping comments). */
  next(): boolean {
    for (;;) {
      if (this.nextInLine()) return true;
      if (!this.skipLine()) return false;
    }
  }

  /** The current token's text (allocates). */
  token(): string {
    const { start, end } = this;
    // Tokens are sliced from a latin1 string of a window of the bytes (a flat string, so the
    // slice and the number parse after it are as fast as on a whole-file string), never from
    // one string of the whole file.
    if (start < this.windowStart || end > this.windowStart + this.window.length) {
      this.windowStart = start;
      this.window = bytesToLatin1(this.bytes.subarray(start, Math.min(this.bytes.length, start + Math.max(WINDOW, end - start))));
    }
    return this.window.slice(start - this.windowStart, end - this.windowStart);
  }

  /** parseDecimal(token()), without building the token's string where it can (decimalBytes.ts). */
  decimal(): number {
    return parseDecimalBytes(this.bytes, this.start, this.end);
  }

  /** Number(token()), the same way. */
  count(): number {
    return parseCountBytes(this.bytes, this.start, this.end);
  }

  /** Whether the current token is exactly `word`, without allocating. */
  tokenIs(word: string): boolean {
    if (this.end - this.start !== word.length) return false;
    for (let i = 0; i < word.length; i++) if (this.bytes[this.start + i] !== word.charCodeAt(i)) return false;
    return true;
  }

  /** Whether the current token is `word` (lower-case letters) in any ASCII case, without allocating. */
  tokenIsIgnoringCase(word: string): boolean {
    if (this.end - this.start !== word.length) return false;
    for (let i = 0; i < word.length; i++) {
      if ((this.bytes[this.start + i] | 0x20) !== word.charCodeAt(i)) return false;
    }
    return true;
  }
}
