import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { gpuBrowserMissing, openGpuPage, type GpuPage } from './gpu/gpuBrowser.js';
import type { GpuTestPage } from './gpu/page.js';

const SCREENSHOTS = join(resolve(dirname(fileURLToPath(import.meta.url)), '../..'), 'test-results/screenshots');

/**
 * A real three.js scene through the GPU backend: a textured MeshStandardMaterial teapot, bent by a Bernstein
 * lattice, casting a directional light's shadow on a ground plane; the same deformation by the CPU backend
 * must look the same (and the GPU one must differ from the rest shape, shadow included); also with per-vertex
 * weights × strength on a falloff lattice (the weighted program through three's material and shadow chunks).
 */
describe.skipIf(gpuBrowserMissing() !== undefined)('GPU backend in a three.js scene (SwiftShader)', () => {
  let gpu: GpuPage;
  // four rows of panels (the fourth: weights + falloff)
  beforeAll(async () => { gpu = await openGpuPage({ width: 960, height: 990 }); }, 120_000);
  afterAll(async () => { await gpu?.close(); });

  it('draws the CPU backend\'s picture: lighting, texture and shadow follow the deformation', async () => {
    const report = await gpu.page.evaluate(() => (window as unknown as { __gpu: GpuTestPage }).__gpu.renderComparison());
    mkdirSync(SCREENSHOTS, { recursive: true });
    writeFileSync(join(SCREENSHOTS, 'gpu-backend-scene.png'), await gpu.page.screenshot());
    console.log(JSON.stringify(report));
    expect(gpu.errors).toEqual([]);
    expect(report.looks.length).toBe(4); // the fourth: per-vertex weights on a falloff lattice (its shell on the teapot's top)
    for (const look of report.looks) {
      expect(look.gpuVsRest.changed, `${look.name}: the deformation shows`).toBeGreaterThan(0.03);
      expect(look.cpuVsGpu.mean, `${look.name}: mean channel difference CPU vs GPU`).toBeLessThan(0.5);
      expect(look.cpuVsGpu.changed, `${look.name}: share of pixels that differ CPU vs GPU`).toBeLessThan(0.002);
    }
    // a drag after the first frame: three point ranges queued, uploaded (and cleared) by the render, right picture
    expect(report.drag.rangesQueued).toBe(3);
    expect(report.drag.rangesAfterRender).toBe(0);
    expect(report.drag.gpuVsBefore.changed, 'the drag shows').toBeGreaterThan(0.005);
    expect(report.drag.cpuVsGpu.changed, 'after the drag: share of pixels that differ CPU vs GPU').toBeLessThan(0.002);
    // the patched depth material matters: with three's own, the shadow stays at the rest shape
    expect(report.cpuVsGpuRestShadow.changed).toBeGreaterThan(5 * report.looks[0]!.cpuVsGpu.changed + 0.002);
  }, 120_000);
});
