import { availableParallelism, loadavg } from 'node:os';
import type { Page } from 'playwright-core';
import { hook } from './editorDriver.js';
import { bounds } from '../assets/pointSets.js';

/** Bounding-box diagonal of flat xyz positions: the scale for "relative to model size" tolerances. */
export function sizeOf(positions: ArrayLike<number>): number {
  const { min, max } = bounds(positions);
  return Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
}

/** Screen-space box around all control points (the lattice encloses the model). */
export async function latticeScreenBox(page: Page): Promise<{ x: number; y: number; width: number; height: number; centre: [number, number] }> {
  const n = await hook(page, 'controlPointCount');
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const [x, y] = await hook(page, 'controlPointToScreen', i);
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  return { x: x0, y: y0, width: x1 - x0, height: y1 - y0, centre: [(x0 + x1) / 2, (y0 + y1) / 2] };
}

/** The lil-gui panel's rectangle in page coordinates (undefined if there is none). */
export async function panelBox(page: Page): Promise<{ x: number; y: number; width: number; height: number } | undefined> {
  return page.evaluate(() => {
    const el = document.querySelector('.lil-gui.lil-root, .lil-gui.root');
    if (!el) return undefined;
    const r = el.getBoundingClientRect();
    return { x: r.left, y: r.top, width: r.width, height: r.height };
  });
}

export function inside(p: [number, number], r: { x: number; y: number; width: number; height: number }): boolean {
  return p[0] >= r.x && p[0] <= r.x + r.width && p[1] >= r.y && p[1] <= r.y + r.height;
}

/**
 * The bound a browser test puts on main-thread long tasks: `goalMs` on an idle machine, stretched by the
 * load average per core above one. Long tasks are wall-clock: while other test files, builds or browsers
 * keep every core busy, the page's main thread waits for a core inside its tasks. Read at the assertion,
 * so it sees the load the measured work ran under.
 */
export function longTaskLimitMs(goalMs: number): number {
  const perCore = loadavg()[0]! / Math.max(1, availableParallelism());
  const limit = Math.round(goalMs * Math.max(1, perCore));
  if (limit > goalMs) console.log(`long-task bound ${limit} ms (goal ${goalMs} ms; load average per core ${perCore.toFixed(1)})`);
  return limit;
}
