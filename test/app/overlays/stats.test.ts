import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { StatsOverlay } from '../../../src/app/overlays/stats.js';

describe('StatsOverlay', () => {
  beforeEach(() => { vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'performance'] }); });
  afterEach(() => { vi.useRealTimers(); });

  const overlay = () => {
    const element = { textContent: '', title: '' } as unknown as HTMLElement;
    const stats = new StatsOverlay(element);
    stats.vertices = 12345;
    stats.controlPoints = 64;
    stats.backend = 'gpu';
    return { element, stats };
  };

  it('during a drag the timings reach the text at most every 250 ms, the last one always', () => {
    const { element, stats } = overlay();
    stats.render();
    expect(element.textContent).toBe('12,345 vertices · 64 control points · 0.0 ms per frame · GPU deform');
    let writes = 0;
    let last = element.textContent;
    for (let step = 1; step <= 60; step++) { // 60 drag steps at 16 ms: ~1 s
      stats.lastUpdateMs = step / 10;
      stats.render();
      if (element.textContent !== last) { writes++; last = element.textContent; }
      vi.advanceTimersByTime(16);
    }
    expect(writes).toBeGreaterThanOrEqual(3);
    expect(writes).toBeLessThanOrEqual(5);
    vi.advanceTimersByTime(250);
    expect(element.textContent).toContain('6.0 ms per frame'); // the last step's value, not a stale one
  });

  it('shows any other change at once (counts, backend, volume)', () => {
    const { element, stats } = overlay();
    stats.render();
    stats.vertices = 99;
    stats.render();
    expect(element.textContent).toMatch(/^99 vertices/);
    stats.backend = 'cpu';
    stats.render();
    expect(element.textContent).toMatch(/CPU deform/);
    stats.volume = 'volume 100.0%';
    stats.render();
    expect(element.textContent).toMatch(/volume 100\.0%$/);
  });
});
