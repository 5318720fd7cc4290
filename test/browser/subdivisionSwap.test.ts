// Issue item 20 (part): during a subdivision the scene keeps the old geometry and its bound deformer
// until the new ones are bound, and swaps them in within one task, so whatever reads the model meanwhile
// (hover, export: the deformed positions) sees one consistent model and never throws.
import { describe, expect, it, vi } from 'vitest';
import { screenshot, editorPerScenario } from './harness.js';
import { hook, typeInto } from './editorDriver.js';

vi.setConfig({ testTimeout: 240_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

type Check = { vertices: number; positions: number; scene: number };

describe('subdivision swap', () => {
  it('every task and animation frame during a subdivision reads one consistent, bound model', async () => {
    await withEditor(async ({ page }) => {
      const before = await hook(page, 'modelInfo');
      // sample on every task (a setTimeout chain) and every animation frame until told to stop
      await page.evaluate(() => {
        const w = window as unknown as { __latticework: { modelReadCheck(): Check }; __reads: { samples: Check[]; errors: string[]; stop: boolean } };
        const reads = { samples: [] as Check[], errors: [] as string[], stop: false };
        w.__reads = reads;
        const read = () => {
          try { reads.samples.push(w.__latticework.modelReadCheck()); } catch (error) { reads.errors.push(String(error)); }
        };
        const task = () => { read(); if (!reads.stop) setTimeout(task, 0); };
        const frame = () => { read(); if (!reads.stop) requestAnimationFrame(frame); };
        task();
        requestAnimationFrame(frame);
      });
      // level 2: ~62k vertices, over the bind worker's threshold, so the bind waits on a worker
      await typeInto(page, 'subdivision', '2');
      await page.waitForFunction((n) => {
        const api = (window as any).__latticework;
        return api.ready && api.modelInfo().vertices > n && api.undoLabel() === 'Subdivision' && !document.getElementById('subdivision-progress');
      }, before.vertices, { timeout: 120_000, polling: 100 });
      await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
      const reads = await page.evaluate(() => {
        const r = (window as unknown as { __reads: { samples: Check[]; errors: string[]; stop: boolean } }).__reads;
        r.stop = true;
        return r;
      });
      const after = await hook(page, 'modelInfo');
      expect(reads.errors, 'reads that threw').toEqual([]);
      const inconsistent = reads.samples.filter((s) => s.positions !== s.vertices || s.scene !== s.vertices);
      expect(inconsistent.slice(0, 5), `${inconsistent.length} of ${reads.samples.length} reads saw two models`).toEqual([]);
      const counts = new Set(reads.samples.map((s) => s.vertices));
      expect([...counts].sort((a, b) => a - b), 'the old model until the swap, then the new one').toEqual([before.vertices, after.vertices]);
      await screenshot(page, 'subdivision-swap-level2');
    });
  });
});
