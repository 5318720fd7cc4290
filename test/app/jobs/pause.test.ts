import { describe, expect, it } from 'vitest';
import { pauseEvery, yieldToBrowser } from '../../../src/app/jobs/pause.js';

describe('pauseEvery', () => {
  it('resolves within the budget without yielding, and rejects with cancelled() once aborted', async () => {
    const controller = new AbortController();
    const pause = pauseEvery(1e9, controller.signal, () => new RangeError('stopped'));
    let macrotaskRan = false;
    setTimeout(() => { macrotaskRan = true; }, 0);
    await pause();
    expect(macrotaskRan, 'no yield inside the budget').toBe(false);
    controller.abort();
    await expect(pause()).rejects.toThrow(RangeError);
  });

  it('yields to a macrotask once the budget is spent', async () => {
    const pause = pauseEvery(0);
    let macrotaskRan = false;
    setTimeout(() => { macrotaskRan = true; }, 0);
    await new Promise((r) => setTimeout(r, 1));
    macrotaskRan = false;
    setTimeout(() => { macrotaskRan = true; }, 0);
    await pause();
    await yieldToBrowser();
    expect(macrotaskRan).toBe(true);
  });
});
