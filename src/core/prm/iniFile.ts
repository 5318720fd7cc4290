// The INI dialect of Python's configparser.RawConfigParser with its defaults (what PyGeM reads .prm
// files with), keeping the line of every value line so errors can name it:
// - `[name]` starts a section (names are case-sensitive; `[DEFAULT]` holds fallbacks for every section);
// - `key: value` or `key = value`, split at the first `:` or `=`; keys are lower-cased, both sides trimmed;
// - a line indented deeper than its key's line continues the value; blank lines inside a value are kept
//   (as empty lines), trailing ones dropped;
// - a line whose first non-blank character is `#` or `;` is a comment, wherever it is; there are no
//   inline comments (`x: 1 # one` has the value "1 # one"), as in RawConfigParser's defaults;
// - a repeated section or a repeated key within a section is an error (configparser's strict mode).
import { FfdError } from '../errors.js';

/** One line of a value, with its 1-based line number in the file. */
export interface IniLine {
  text: string;
  line: number;
}

export interface IniEntry {
  /** The key as written (trimmed, not lower-cased), for messages. */
  written: string;
  /** The key's line. */
  line: number;
  /** The first element is the text after the separator, then one per continuation line. */
  lines: IniLine[];
}

export interface IniSection {
  name: string;
  line: number;
  entries: Map<string, IniEntry>;
}

export interface IniFile {
  sections: Map<string, IniSection>;
  /** `[DEFAULT]`, if the file has one. */
  defaults: IniSection | undefined;
}

const DEFAULT_SECTION = 'DEFAULT';

/** The value as configparser returns it: lines joined with "\n", trailing blank lines dropped. */
export function entryValue(entry: IniEntry): string {
  return entry.lines.map((l) => l.text).join('\n').trimEnd();
}

/** The value's lines as configparser returns them (trailing blank lines dropped). */
export function entryLines(entry: IniEntry): IniLine[] {
  const lines = [...entry.lines];
  while (lines.length > 1 && lines[lines.length - 1].text === '') lines.pop();
  return lines;
}

/** A key in a section, or in [DEFAULT] when the section lacks it (configparser's lookup). */
export function lookup(file: IniFile, section: IniSection, key: string): IniEntry | undefined {
  return section.entries.get(key) ?? file.defaults?.entries.get(key);
}

/** Python's str.strip() whitespace, close enough for text files. */
const isBlank = (text: string): boolean => text.trim() === '';

export function parseIni(text: string, where: (line: number) => string): IniFile {
  const fail = (line: number, message: string): never => { throw new FfdError(`${where(line)}${message}`); };
  const sections = new Map<string, IniSection>();
  let defaults: IniSection | undefined;
  let section: IniSection | undefined;
  let entry: IniEntry | undefined;
  let indent = Number.MAX_SAFE_INTEGER;
  const lines = text.split(/\r\n|\r|\n/);
  for (let l = 0; l < lines.length; l++) {
    const raw = lines[l];
    const line = l + 1;
    const value = raw.trim();
    if (value.startsWith('#') || value.startsWith(';')) continue;
    if (isBlank(raw)) {
      entry?.lines.push({ text: '', line });
      continue;
    }
    const level = raw.length - raw.trimStart().length;
    if (section && entry && level > indent) {
      entry.lines.push({ text: value, line });
      continue;
    }
    indent = level;
    const header = /^\[(.+)\]/.exec(value);
    if (header) {
      const name = header[1];
      const known = name === DEFAULT_SECTION ? defaults : sections.get(name);
      if (known) fail(line, `[${name}] appears twice (first at line ${known.line})`);
      section = { name, line, entries: new Map() };
      if (name === DEFAULT_SECTION) defaults = section; else sections.set(name, section);
      entry = undefined;
      continue;
    }
    if (!section) fail(line, `"${value}" comes before any [section] header`);
    const option = /^(.*?)\s*([=:])\s*(.*)$/.exec(value);
    if (!option || option[1] === '') fail(line, `expected "key: value" or "key = value", got "${value}"`);
    const written = option![1].trimEnd();
    const key = written.toLowerCase();
    const twice = section!.entries.get(key);
    if (twice) fail(line, `[${section!.name}] "${key}" is given twice (first at line ${twice.line})`);
    entry = { written, line, lines: [{ text: option![3].trim(), line }] };
    section!.entries.set(key, entry);
  }
  return { sections, defaults };
}
