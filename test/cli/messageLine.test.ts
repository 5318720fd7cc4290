// The one-line formatter sees whatever a hostile file puts into a message: it must stay linear in
// the text, keep it on one line and cap how much of it is quoted.
import { describe, expect, it } from 'vitest';
import { MESSAGE_LIMIT, oneLine } from '../../src/cli/messageLine.js';

const MB = 1 << 20;

describe('oneLine', () => {
  it('joins lines with one space and keeps spacing within a line', () => {
    expect(oneLine('a:\n   b  c\r\n\td')).toBe('a: b  c d');
    expect(oneLine('no break')).toBe('no break');
  });

  // a vitest timeout of a few seconds is the failure signal: the old regex needs minutes on these
  it.each([
    ['a run of spaces', `x "${' '.repeat(MB)}" y`, true],
    ['a run of spaces around a newline', `x "${' '.repeat(MB / 2)}\n${' '.repeat(MB / 2)}" y`, false],
    ['a run of tabs and carriage returns', `x "${'\t\r'.repeat(MB / 2)}" y`, false],
    ['spaces between words', `x "${'a '.repeat(MB / 2)}" y`, true],
  ])('%s of 1 MB: one capped line that keeps both ends', (_name, text, cut) => {
    const line = oneLine(text);
    expect(line).not.toMatch(/[\n\r]/);
    expect(line.length).toBeLessThanOrEqual(MESSAGE_LIMIT);
    expect(line.startsWith('x "')).toBe(true);
    expect(line.endsWith('" y')).toBe(true);
    expect(/characters left out/.test(line)).toBe(cut);
  }, 5000);

  it('shows terminal control characters instead of sending them', () => {
    expect(oneLine('bad \u001b[2Jname\u0007')).toBe('bad \\x1b[2Jname\\x07');
  });

  it('does not cut a character made of two UTF-16 units', () => {
    const line = oneLine('😀'.repeat(MESSAGE_LIMIT));
    expect(line.length).toBeLessThanOrEqual(MESSAGE_LIMIT);
    expect(line).not.toMatch(/[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/);
  });
});
