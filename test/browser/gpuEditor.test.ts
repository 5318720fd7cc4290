// The editor on the GPU deformation backend (SwiftShader runs vertex-stage texture fetches): default
// backend, a real drag, the CPU backend's picture, ?backend=cpu, and exports equal to the CPU backend's.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, screenshot, VIEWPORT } from './harness.js';
import { controller, download, hook, snapshot } from './editorDriver.js';
import { dragGizmoAxis } from './gizmoDrag.js';
import { decodePng, pixelStats, type Image } from './png.js';
import { latticeScreenBox, sizeOf } from './measure.js';
import { maxAbsDifference } from '../assets/pointSets.js';

vi.setConfig({ testTimeout: 240_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

/** The editor in a fresh context (its own IndexedDB, so nothing is restored) with extra query parameters. */
async function openFresh(page: Page, query: string): Promise<{ page: Page; close: () => Promise<void> }> {
  const context = await page.context().browser()!.newContext({ viewport: VIEWPORT, acceptDownloads: true, deviceScaleFactor: 1 });
  const fresh = await context.newPage();
  fresh.setDefaultTimeout(30_000);
  await fresh.goto(`${page.url().split('?')[0]}?testHook&${query}`, { waitUntil: 'load' });
  await fresh.waitForFunction(() => (window as any).__latticework?.ready === true, undefined, { timeout: 90_000, polling: 100 });
  return { page: fresh, close: () => context.close() };
}

/** The canvas only: the panel column, the status bar (it names the backend) and the messages hidden. */
async function viewOnly(page: Page, name: string): Promise<Image> {
  await page.addStyleTag({ content: '#side, #statusbar, #message { visibility: hidden !important; }' });
  const image = decodePng(await screenshot(page, name));
  await page.addStyleTag({ content: '#side, #statusbar { visibility: visible !important; }' });
  return image;
}

/** Share of pixels whose channels differ by more than `threshold`, and the mean channel difference. */
function imageDifference(a: Image, b: Image, threshold = 24): { changed: number; mean: number } {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let changed = 0;
  let sum = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i]! - b.data[i]!) + Math.abs(a.data[i + 1]! - b.data[i + 1]!) + Math.abs(a.data[i + 2]! - b.data[i + 2]!);
    sum += d / 3;
    if (d > threshold) changed++;
  }
  const n = a.data.length / 4;
  return { changed: changed / n, mean: sum / n };
}

async function expectMatchesCore(page: Page): Promise<void> {
  const deformed = await hook(page, 'deformedPositions');
  const expected = await hook(page, 'expectedPositions');
  expect(deformed.length).toBe(expected.length);
  expect(maxAbsDifference(deformed, expected)).toBeLessThanOrEqual(1e-4 * sizeOf(expected));
}

/** A control point on the top face, over the lid (i, j, k) = (2, 3, 2): moving it visibly bends the teapot. */
async function topPoint(page: Page): Promise<number> {
  const [, ny, nz] = JSON.parse(await hook(page, 'latticeJson')).counts as [number, number, number];
  return (2 * ny + (ny - 1)) * nz + 2;
}

async function setBackendInPanel(page: Page, name: 'cpu' | 'gpu'): Promise<void> {
  await (await controller(page, 'backend', 'View')).locator('select').selectOption(name);
  await page.waitForFunction((n) => (window as any).__latticework.backend() === n && (window as any).__latticework.ready, name, { polling: 100, timeout: 60_000 });
}

/** The same edits on any page: three drag-like steps on two points (the path numeric entry takes). */
async function sameEdits(page: Page): Promise<void> {
  for (let step = 0; step < 3; step++) await hook(page, 'moveControlPoints', [46, 42], [0.12, 0.15, -0.05 * step]);
  await hook(page, 'moveControlPoints', [21], [-0.3, -0.2, 0.1]);
}

describe('editor on the GPU backend (SwiftShader)', () => {
  it('starts on the GPU; a gizmo drag bends the lit teapot; switching to the CPU draws the same picture', async () => {
    await withEditor(async ({ page }) => {
      expect(await hook(page, 'backend')).toBe('gpu');
      expect(await page.locator('#stats').textContent()).toMatch(/GPU deform/);
      const index = await topPoint(page);
      const [x, y] = await hook(page, 'controlPointToScreen', index);
      await page.mouse.click(x, y);
      await page.waitForFunction((i) => (window as any).__latticework.selection().includes(i), index, { polling: 50 });
      const rest = await viewOnly(page, 'gpu-editor-rest');
      const before = await snapshot(page);
      const drag = await dragGizmoAxis(page, index, 200);
      expect(drag, 'no press on a gizmo arrow moved the point').toBeDefined();
      await page.mouse.move(5, 5); // no hover highlight in either picture
      const gpu = await viewOnly(page, 'gpu-editor-drag');
      const after = await snapshot(page);
      expect(maxAbsDifference(before.positions, after.positions), 'the model did not bend').toBeGreaterThan(0.02 * sizeOf(after.positions));
      await expectMatchesCore(page);
      // lit and drawn, not black: many shades inside the lattice box, and the drag shows on screen
      const box = await latticeScreenBox(page);
      const model = pixelStats(gpu, box);
      expect(model.fraction, 'share of the lattice box that is drawn').toBeGreaterThan(0.15);
      expect(model.shades, 'distinct shades (lit, not flat or black)').toBeGreaterThan(40);
      expect(imageDifference(rest, gpu).changed, 'the drag shows in the picture').toBeGreaterThan(0.005);

      await setBackendInPanel(page, 'cpu');
      expect(await page.locator('#stats').textContent()).toMatch(/CPU deform/);
      await page.mouse.move(5, 5);
      const cpu = await viewOnly(page, 'gpu-editor-cpu-same-drag');
      const diff = imageDifference(gpu, cpu);
      console.log(`GPU vs CPU editor picture: ${JSON.stringify(diff)}`);
      expect(diff.changed, 'share of pixels that differ GPU vs CPU').toBeLessThan(0.002);
      expect(diff.mean).toBeLessThan(0.5);
      await expectMatchesCore(page);
      // and back: the GPU again, same picture
      await setBackendInPanel(page, 'gpu');
      await page.mouse.move(5, 5);
      expect(imageDifference(gpu, await viewOnly(page, 'gpu-editor-back-to-gpu')).changed).toBeLessThan(0.002);
    });
  });

  it('a GPU drag evaluates no CPU shape until it ends, however long it is held; the readout reads one after', async () => {
    await withEditor(async ({ page }) => {
      expect(await hook(page, 'backend')).toBe('gpu');
      const index = await topPoint(page);
      const [x, y] = await hook(page, 'controlPointToScreen', index);
      await page.mouse.click(x, y);
      await page.waitForFunction((i) => (window as any).__latticework.selection().includes(i), index, { polling: 50 });
      await page.waitForTimeout(600); // the readout of the click's state has run
      const before = await hook(page, 'cpuShapeEvaluations');
      const during: number[] = [];
      const drag = await dragGizmoAxis(page, index, 120, async () => {
        // held for three of the volume readout's 200 ms ticks, after twelve steps
        await page.waitForTimeout(700);
        during.push(await hook(page, 'cpuShapeEvaluations'));
      });
      expect(drag, 'no press on a gizmo arrow moved the point').toBeDefined();
      expect(during.at(-1), 'CPU shapes evaluated during the drag').toBe(before);
      // after the release the readout reads the shape once
      await page.waitForFunction((n) => (window as any).__latticework.cpuShapeEvaluations() > n, before, { timeout: 10_000, polling: 50 });
      await page.waitForTimeout(600);
      expect(await hook(page, 'cpuShapeEvaluations')).toBe(before + 1);
    });
  });

  it('x-ray, wireframe and volume colours restyle the GPU backend\'s patched materials like the CPU ones', async () => {
    await withEditor(async ({ page }) => {
      await sameEdits(page);
      const looks: Record<string, Image> = {};
      for (const backend of ['gpu', 'cpu'] as const) {
        if (backend === 'cpu') await setBackendInPanel(page, 'cpu');
        await (await controller(page, 'volume colours', 'View')).locator('input').check();
        await (await controller(page, 'wireframe', 'View')).locator('input').check();
        await page.mouse.move(5, 5);
        looks[backend] = await viewOnly(page, `gpu-editor-volume-wireframe-${backend}`);
        await (await controller(page, 'volume colours', 'View')).locator('input').uncheck();
        await (await controller(page, 'wireframe', 'View')).locator('input').uncheck();
      }
      const diff = imageDifference(looks.gpu!, looks.cpu!);
      console.log(`volume colours + wireframe, GPU vs CPU: ${JSON.stringify(diff)}`);
      expect(pixelStats(looks.gpu!).shades).toBeGreaterThan(20);
      expect(diff.changed).toBeLessThan(0.01);
    });
  });

  it('?backend=cpu starts on the CPU; exports after the same edits are byte-identical on both backends', async () => {
    await withEditor(async ({ page }) => {
      await sameEdits(page);
      const gpuFiles = [await download(page, 'Export OBJ'), await download(page, 'Export GLB')];
      const cpuPage = await openFresh(page, 'backend=cpu');
      let cpuFiles: { name: string; bytes: Buffer }[];
      try {
        expect(await hook(cpuPage.page, 'backend')).toBe('cpu');
        expect(await cpuPage.page.locator('#stats').textContent()).toMatch(/CPU deform/);
        await sameEdits(cpuPage.page);
        cpuFiles = [await download(cpuPage.page, 'Export OBJ'), await download(cpuPage.page, 'Export GLB')];
      } finally {
        await cpuPage.close();
      }
      for (let i = 0; i < 2; i++) {
        expect(cpuFiles[i]!.name).toBe(gpuFiles[i]!.name);
        expect(cpuFiles[i]!.bytes.length).toBeGreaterThan(1000);
        expect(cpuFiles[i]!.bytes.equals(gpuFiles[i]!.bytes), `${gpuFiles[i]!.name}: GPU and CPU exports differ`).toBe(true);
      }
    });
  });
});
