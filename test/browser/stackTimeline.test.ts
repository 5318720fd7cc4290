// The timeline with several lattices, by mouse and keys: lattice 2 (around B, after lattice 1 in B's stack)
// keyed at 0 s and 1 s, then lattice 1 made active and keyed too; scrubbing poses BOTH lattices from
// their own keys (each object still the composed stack), and the animated GLB of the stacked scene
// bakes one morph target per frame on every mesh (validated, and loaded by three's GLTFLoader).
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { describe, expect, it, vi } from 'vitest';
import type { Download, Page } from 'playwright-core';
import { parseLattice, type Lattice, type Vec3 } from '../../src/core/index.js';
import { editorPerScenario, screenshot, STEP_TIMEOUT } from './harness.js';
import { hook, waitForMessage } from './editorDriver.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });
const scenario = editorPerScenario();
type Probe = import('../../src/app/testHook.js').TimelineProbe;
const validator = createRequire(import.meta.url)('gltf-validator') as { validateBytes(data: Uint8Array, options?: object): Promise<{ issues: { numErrors: number; messages: { code: string; message: string }[] } }> };

function probe<K extends keyof Probe>(page: Page, method: K, ...args: Parameters<Probe[K]>): Promise<Awaited<ReturnType<Probe[K]>>> {
  return page.evaluate(async ([m, a]) => {
    const t = (window as unknown as { __latticework: { timeline: Record<string, (...x: unknown[]) => unknown> } }).__latticework.timeline;
    return await t[m](...a);
  }, [method, args] as [string, unknown[]]) as never;
}
async function clickTrack(page: Page, time: number): Promise<void> {
  const [x, y] = await probe(page, 'trackPoint', time);
  await page.mouse.click(x, y + 14);
}
async function dragPoint(page: Page, index: number, dx: number, dy: number): Promise<void> {
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let s = 1; s <= 5; s++) await page.mouse.move(x + (dx * s) / 5, y + (dy * s) / 5);
  await page.mouse.up();
}
const stacks = (page: Page) => hook(page, 'latticeStacks');
const json = async (page: Page, id: string) => (await stacks(page)).lattices.find((l) => l.id === id)!.json;

function stackError(s: Awaited<ReturnType<typeof stacks>>): number {
  const lattices = new Map<string, Lattice>(s.lattices.map((l) => [l.id, parseLattice(l.json)]));
  let worst = 0;
  for (const o of s.objects) {
    const chain = o.stack.map((id) => lattices.get(id)!);
    for (let i = 0; i < o.rest.length; i += 3) {
      let p: Vec3 = [o.rest[i]!, o.rest[i + 1]!, o.rest[i + 2]!];
      for (const l of chain) p = l.evaluate(p).map(Math.fround) as Vec3;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(o.deformed[i + c]! - p[c]!));
    }
  }
  return worst;
}
const TOL = 1e-4;

describe('the timeline with several lattices', () => {
  it('scrubbing poses every lattice from its own keys; the animated GLB bakes the stacks per frame', () => scenario(async ({ page }) => {
    await hook(page, 'addObjects', 'sphere', 1);
    await expect.poll(async () => (await stacks(page)).objects.length, { timeout: STEP_TIMEOUT }).toBe(2);
    await hook(page, 'refitScene');
    await page.locator('.lw-outliner > li', { hasText: 'sphere' }).locator('.lw-object-name').click();
    await page.getByRole('button', { name: 'Add lattice', exact: true }).click();
    await waitForMessage(page, /the scene deforms on the CPU/);
    await expect.poll(async () => (await stacks(page)).objects.map((o) => o.stack), { timeout: STEP_TIMEOUT }).toEqual([['L1'], ['L1', 'L2']]);
    await page.locator('#toolbar button', { hasText: 'Frame' }).click();

    // lattice 2 (active): keys at 0 s (rest) and 1 s (a point dragged)
    const l2at0 = await json(page, 'L2');
    await page.keyboard.press('k');
    await clickTrack(page, 1);
    await dragPoint(page, 1 * 16 + 3 * 4 + 2, 30, -70);
    await expect.poll(() => json(page, 'L2'), { timeout: STEP_TIMEOUT }).not.toBe(l2at0);
    await page.keyboard.press('k');
    expect(await probe(page, 'keyTimes')).toEqual([0, 1]);
    const l2at1 = await json(page, 'L2');

    // lattice 1 made active: its own (empty) timeline; keyed at 1 s (rest) and 0 s (a point dragged)
    await page.locator('.lw-lattice-list li', { hasText: 'Lattice' }).first().locator('.lw-object-name').click();
    await expect.poll(async () => (await stacks(page)).active, { timeout: STEP_TIMEOUT }).toBe('L1');
    expect(await probe(page, 'keyTimes')).toEqual([]);
    const l1at1 = await json(page, 'L1');
    await page.keyboard.press('k');
    await clickTrack(page, 0);
    // scrubbing to 0 s: lattice 2, inactive, takes its own key at 0 s
    await expect.poll(() => json(page, 'L2'), { timeout: STEP_TIMEOUT }).toBe(l2at0);
    await dragPoint(page, 2 * 16 + 3 * 4 + 1, -40, -60);
    await expect.poll(() => json(page, 'L1'), { timeout: STEP_TIMEOUT }).not.toBe(l1at1);
    await page.keyboard.press('k');
    expect(await probe(page, 'keyTimes')).toEqual([0, 1]);
    const l1at0 = await json(page, 'L1');
    expect(stackError(await stacks(page))).toBeLessThan(TOL);

    // scrub to 1 s: both lattices at their 1 s keys; every object the composed stack
    await clickTrack(page, 1);
    await expect.poll(async () => [await json(page, 'L1'), await json(page, 'L2')], { timeout: STEP_TIMEOUT }).toEqual([l1at1, l2at1]);
    await expect.poll(async () => stackError(await stacks(page)), { timeout: STEP_TIMEOUT }).toBeLessThan(TOL);
    // 0.5 s: both between their keys
    await clickTrack(page, 0.5);
    await expect.poll(() => json(page, 'L2'), { timeout: STEP_TIMEOUT }).not.toBe(l2at1);
    const mid = await stacks(page);
    for (const [id, k0, k1] of [['L1', l1at0, l1at1], ['L2', l2at0, l2at1]] as const) {
      const now = mid.lattices.find((l) => l.id === id)!.json;
      expect(now).not.toBe(k0);
      expect(now).not.toBe(k1);
    }
    expect(stackError(mid)).toBeLessThan(TOL);
    await screenshot(page, 'stack-timeline-mid');

    // the animated GLB: one morph target per frame (0..1 s at 24 fps: 25) on every mesh
    const [file]: [Download, void] = await Promise.all([
      page.waitForEvent('download', { timeout: STEP_TIMEOUT * 2 }),
      page.click('#timeline button[data-action="export"]'),
    ]);
    const bytes = await readFile(await file.path());
    const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 20 });
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages)).toBe(0);
    const info = await probe(page, 'gltfInfo', [...bytes]);
    expect(info.meshes).toBeGreaterThanOrEqual(2); // the teapot's meshes and the sphere's
    expect(info.morphTargets).toEqual(Array.from({ length: info.meshes }, () => 25));
    expect(info.animations).toHaveLength(1);
    expect(info.animations[0]!.duration).toBeCloseTo(1, 5);
  }));
});
