// The message line: a warning is not replaced by plain info of the same task (issue item 18: modal G's
// "Grab points: done" came after "Not keyed" in the same task and hid it).
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { MessageLine } from '../../../src/app/overlays/message.js';

function fakeElement() {
  const classes = new Set<string>();
  return {
    textContent: '' as string | null,
    hidden: true,
    classList: {
      toggle: (c: string, on: boolean) => { if (on) classes.add(c); else classes.delete(c); return on; },
      remove: (...cs: string[]) => { for (const c of cs) classes.delete(c); },
      contains: (c: string) => classes.has(c),
    },
  };
}

describe('MessageLine', () => {
  beforeEach(() => { vi.useFakeTimers(); });
  afterEach(() => { vi.useRealTimers(); });

  it('plain info after a warning in the same task does not replace it; the next task\'s does', () => {
    const el = fakeElement();
    const line = new MessageLine(el as unknown as HTMLElement);
    line.show('Moving…');
    line.warn('Not keyed: the playhead is between keys');
    line.show('Grab points: done');
    expect(el.textContent).toBe('Not keyed: the playhead is between keys');
    expect(el.classList.contains('warning')).toBe(true);
    expect(el.hidden).toBe(false);
    vi.advanceTimersByTime(0); // the next task
    line.show('Key set at 0.50 s · frame 12');
    expect(el.textContent).toBe('Key set at 0.50 s · frame 12');
    expect(el.classList.contains('warning')).toBe(false);
  });

  it('an error in the same task still replaces a warning; a warning fades later than info', () => {
    const el = fakeElement();
    const line = new MessageLine(el as unknown as HTMLElement);
    line.warn('Not keyed');
    line.error('Export failed');
    expect(el.textContent).toBe('Export failed');
    expect(el.classList.contains('error')).toBe(true);
    vi.advanceTimersByTime(1);
    line.warn('Not keyed');
    vi.advanceTimersByTime(4001);
    expect(el.hidden).toBe(false);
    vi.advanceTimersByTime(6000);
    expect(el.hidden).toBe(true);
    line.dispose();
  });
});
