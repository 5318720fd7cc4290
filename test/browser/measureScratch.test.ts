import { describe, it, vi } from 'vitest';
import { compositedEditors, dropFile } from './compositedEditor.js';
import { binaryPly, glb, gridSphere, objText } from './bigModels.js';
import { attribute, longTasks, pageNow, startProfiler, watchLongTasks } from './longTaskProfile.js';
import { typeInto } from './editorDriver.js';

vi.setConfig({ testTimeout: 600_000, hookTimeout: 180_000 });
const open = compositedEditors();
const withEditor = async (run: (e: { page: import('playwright-core').Page }) => Promise<void>) => { const e = await open(process.env.QUERY ?? ''); try { await run(e); } finally { await e.close(); } };
const RINGS = Number(process.env.RINGS ?? 999), SEGMENTS = Number(process.env.SEGMENTS ?? 1000);
const FORMATS = (process.env.FORMATS ?? 'ply,obj,glb').split(',');

describe('measure', () => {
  for (const format of FORMATS) {
    it(`import ${format}`, async () => {
      const g = gridSphere(RINGS, SEGMENTS);
      const bytes = format === 'ply' ? binaryPly(g) : format === 'obj' ? objText(g) : glb(g);
      await withEditor(async ({ page }) => {
        await watchLongTasks(page);
        const prof = await startProfiler(page);
        const t0 = await pageNow(page);
        await dropFile(page, `big.${format}`, bytes);
        await page.waitForFunction((v) => (window as any).__latticework.modelInfo().vertices === v, g.vertices, { timeout: 300_000, polling: 200 });
        await page.waitForTimeout(1500);
        const t1 = await pageNow(page);
        const profile = await prof.stop();
        const tasks = (await longTasks(page)).filter((t) => t.start >= t0);
        console.log(`${format} ${g.vertices} vertices, ${(bytes.length / 1e6).toFixed(1)} MB: ${(t1 - t0 - 1500).toFixed(0)} ms to model; tasks > 50 ms: ${tasks.map((t) => t.duration.toFixed(0)).join(', ')}`);
        for (const line of attribute(profile, prof.offset, tasks)) console.log(line);
      });
    });
  }
  if (process.env.SUBDIV) it('subdivision level 3 teapot', async () => {
    await withEditor(async ({ page }) => {
      await watchLongTasks(page);
      const prof = await startProfiler(page);
      const t0 = await pageNow(page);
      await typeInto(page, 'subdivision', '3');
      await page.waitForFunction(() => (window as any).__latticework.modelInfo().vertices > 150000, undefined, { timeout: 300_000, polling: 200 });
      await page.waitForTimeout(1500);
      const profile = await prof.stop();
      const tasks = (await longTasks(page)).filter((t) => t.start >= t0);
      console.log(`subdivision 3: tasks > 50 ms: ${tasks.map((t) => t.duration.toFixed(0)).join(', ')}`);
      for (const line of attribute(profile, prof.offset, tasks)) console.log(line);
    });
  });
});
