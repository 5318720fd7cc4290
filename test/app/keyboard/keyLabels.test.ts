// Panel labels that name a key ("box select (B)", "lock x (Alt+X)", the status bar's "? shortcuts") are
// derived from the keymap like the tooltips (issue item 20's D): none is spelled by hand in the sources.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { keyBinding } from '../../../src/app/keyboard/keymap.js';
import { allKeyNames, keysOf } from '../../../src/app/keyboard/keyNames.js';
import { KEY_LABELS, STATUS_HINT } from '../../../src/app/keyboard/keyLabels.js';

const ROOT = join(import.meta.dirname, '../../..');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : name.endsWith('.ts') ? [path] : [];
  });
}

describe('labels that name a key', () => {
  it('each names the first key the keymap gives its action, and that key does the action', () => {
    for (const [name, { text, action }] of Object.entries(KEY_LABELS)) {
      const key = keysOf(action)[0];
      expect(key, `${name}: ${action} has a key`).toBeDefined();
      expect(keyBinding(key!.press)?.action, name).toBe(action);
      expect(KEY_LABELS[name as keyof typeof KEY_LABELS].label, name).toBe(`${text} (${key!.name})`);
    }
  });

  it('keeps the labels the browser tests and docs name (today\'s keys)', () => {
    const labels = Object.values(KEY_LABELS).map((l) => l.label);
    for (const l of ['box select (B)', 'mirror (M)', 'Frame lattice (F)', 'proportional (O)', 'lock x (Alt+X)', 'lock y (Alt+Y)',
      'lock z (Alt+Z)', 'surface tool (D)', 'Shortcuts (?)']) expect(labels).toContain(l);
    expect(STATUS_HINT).toMatch(/ · \? shortcuts$/);
  });

  it('no panel label or the status bar hint spells a key by hand', () => {
    const keys = new Set(allKeyNames());
    const offenders: string[] = [];
    for (const file of sources(join(ROOT, 'src/app'))) {
      const text = readFileSync(file, 'utf8');
      // .name('mirror (M)') or .name(`lock ${a} (Alt+${A})`): a key in parentheses in a literal label
      for (const m of text.matchAll(/\.name\(\s*(?:'([^']*)'|"([^"]*)"|`([^`]*)`)/g)) {
        const label = m[1] ?? m[2] ?? m[3]!;
        const inParens = /\(([^()]*)\)\s*$/.exec(label)?.[1];
        if (inParens && (keys.has(inParens) || /^(Alt|Ctrl|Shift)\+/.test(inParens))) offenders.push(`${file}: ${label}`);
      }
    }
    const html = readFileSync(join(ROOT, 'index.html'), 'utf8');
    const hint = /<span id="hint">([^<]*)<\/span>/.exec(html)?.[1] ?? '';
    if (/\? shortcuts/.test(hint)) offenders.push(`index.html #hint: ${hint}`);
    expect(offenders).toEqual([]);
  });
});
