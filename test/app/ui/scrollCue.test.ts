import { afterEach, describe, expect, it, vi } from 'vitest';
import { panelScrollCue } from '../../../src/app/ui/scrollCue.js';

/** A scrolling column that counts its layout reads (each one a forced layout in a browser). */
function column(scrollHeight: number, clientHeight: number) {
  const el = { reads: 0, scrollTop: 0, firstElementChild: null, addEventListener: () => undefined,
    get clientHeight() { el.reads++; return clientHeight; }, get scrollHeight() { el.reads++; return scrollHeight; } };
  return el;
}

describe('panelScrollCue', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('reads the layout once in the next frame, however often it is asked to update before it', () => {
    const frames: FrameRequestCallback[] = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
    const scroll = column(900, 300);
    const cue = { hidden: true, addEventListener: () => undefined };
    const { update } = panelScrollCue(scroll as unknown as HTMLElement, cue as unknown as HTMLElement);
    update(); update(); update(); // the panel's refreshes during start-up
    expect(scroll.reads, 'no layout read before the frame').toBe(0);
    expect(frames).toHaveLength(1);
    frames.shift()!(0);
    expect(cue.hidden, 'part of the column is below the fold').toBe(false);
    const reads = scroll.reads;
    update();
    frames.shift()!(0);
    expect(scroll.reads - reads).toBe(2); // one check: clientHeight and scrollHeight
  });

  it('hides the cue once the column is scrolled to its end', () => {
    const frames: FrameRequestCallback[] = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
    const scroll = column(300, 300);
    const cue = { hidden: false, addEventListener: () => undefined };
    panelScrollCue(scroll as unknown as HTMLElement, cue as unknown as HTMLElement);
    frames.shift()!(0);
    expect(cue.hidden).toBe(true);
  });
});
