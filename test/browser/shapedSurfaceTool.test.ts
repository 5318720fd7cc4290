// Issue 20 (every tool working on a shaped lattice's points): the surface tool, pins and preserve volume
// on a cylinder and on a sphere, driven with the mouse and keyboard. The axis ring (and the sphere's
// poles) move as one point, so they stay tied through the drags.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, screenshot } from './harness.js';
import { controller, hook, waitForModelChange } from './editorDriver.js';
import { latticeScreenBox, sizeOf } from './measure.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

const dist = (a: number[], b: number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

async function frames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
}

async function drag(page: Page, from: [number, number], to: [number, number]): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  const steps = 6;
  for (let i = 1; i <= steps; i++) await page.mouse.move(from[0] + ((to[0] - from[0]) * i) / steps, from[1] + ((to[1] - from[1]) * i) / steps);
  await page.mouse.up();
  await frames(page);
}

async function pickShape(page: Page, kind: 'cylinder' | 'sphere'): Promise<number[]> {
  await (await controller(page, 'shape', 'Lattice')).locator('select').selectOption(kind);
  await page.waitForFunction((k) => JSON.parse((window as any).__latticework.latticeJson()).shape?.kind === k, kind);
  return JSON.parse(await hook(page, 'latticeJson')).counts as number[];
}

/** The groups that sit on one point at rest: a cylinder's axis ring per height, a sphere's pole rings per radius. */
function tiedGroups(kind: 'cylinder' | 'sphere', [nx, ny, nz]: number[]): number[][] {
  const at = (i: number, j: number, k: number) => (i * ny! + j) * nz! + k;
  const ring = (i: number, k: number) => Array.from({ length: ny! }, (_, j) => at(i, j, k));
  if (kind === 'cylinder') return Array.from({ length: nz! }, (_, k) => ring(0, k));
  const groups: number[][] = [];
  for (let i = 1; i < nx!; i++) groups.push(ring(i, 0), ring(i, nz! - 1));
  return groups;
}

async function expectTied(page: Page, groups: number[][]): Promise<void> {
  for (const g of groups) {
    const first = await hook(page, 'controlPoint', g[0]!);
    for (const q of g) expect(await hook(page, 'controlPoint', q), `tied point ${q}`).toEqual(first);
  }
}

describe('surface tool on shaped lattices', () => {
  it('drags under the cursor, pins hold, preserve volume keeps the volume, on a cylinder and a sphere', async () => {
    await withEditor(async ({ page }) => {
      const before = await hook(page, 'modelInfo');
      await page.evaluate(() => void (window as any).__latticework.setModel('sphere'));
      await waitForModelChange(page, before);
      const size = sizeOf(await hook(page, 'deformedPositions'));
      const counts = await pickShape(page, 'cylinder');
      const groups = tiedGroups('cylinder', counts);
      const box = await latticeScreenBox(page);
      const [cx, cy] = box.centre;
      const a: [number, number] = [cx, cy - 0.12 * box.height];
      const b: [number, number] = [cx - 0.1 * box.width, cy + 0.06 * box.height];

      await page.mouse.move(cx + 5, cy + 5);
      await page.keyboard.press('d');
      expect((await hook(page, 'surface')).mode).toBe(true);
      await page.mouse.move(a[0], a[1]);
      await frames(page);
      let s = await hook(page, 'surface');
      expect(s.hover, 'a surface point under the cursor').not.toBeNull();
      const volume0 = s.volume!.volume;

      // a drag lands the picked point under the cursor (no error: the solver takes the cylinder)
      const to: [number, number] = [a[0] + 60, a[1] - 40];
      await drag(page, a, to);
      s = await hook(page, 'surface');
      expect(s.lastDrag, 'the drag solved').not.toBeNull();
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target), 'solved point = drag target').toBeLessThan(1e-6 * size);
      const [tx, ty] = await hook(page, 'worldToScreen', s.lastDrag!.target as [number, number, number]);
      expect(Math.hypot(tx - to[0], ty - to[1]), 'target under the cursor').toBeLessThan(1.5);
      expect(Math.abs(s.volume!.volume - volume0) / volume0, 'a free drag changes the volume').toBeGreaterThan(1e-3);
      await expectTied(page, groups);
      await screenshot(page, 'shaped-surface-01-cylinder-drag');

      // Alt+click pins a point; a second drag leaves it where it is
      await page.mouse.move(b[0], b[1]);
      await frames(page);
      expect((await hook(page, 'surface')).hover, 'the pin spot is on the model').not.toBeNull();
      await page.keyboard.down('Alt');
      await page.mouse.click(b[0], b[1]);
      await page.keyboard.up('Alt');
      s = await hook(page, 'surface');
      expect(s.pins.length).toBe(3);
      const pinBefore = s.pinsDeformed;
      await drag(page, a, [a[0] - 40, a[1] - 50]);
      s = await hook(page, 'surface');
      expect(dist(s.pinsDeformed, pinBefore), 'the pin holds').toBeLessThan(1e-6 * size);
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target)).toBeLessThan(1e-6 * size);

      // preserve volume across a drag on the cylinder, the pin still held
      const checkbox = (await controller(page, 'preserve volume', 'Surface')).locator('input');
      await checkbox.check();
      const v1 = (await hook(page, 'surface')).volume!.volume;
      await drag(page, a, [a[0] + 50, a[1] + 40]);
      s = await hook(page, 'surface');
      expect(Math.abs(s.volume!.volume - v1) / v1, 'volume kept on the cylinder').toBeLessThanOrEqual(1e-4);
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target), 'the drag still lands').toBeLessThan(1e-6 * size);
      expect(dist(s.pinsDeformed, pinBefore), 'the pin holds').toBeLessThan(1e-6 * size);
      await expectTied(page, groups);
      await screenshot(page, 'shaped-surface-02-cylinder-pinned-preserved');

      // a sphere (a fresh fit: the deformation and the pins' positions start again from rest)
      const sphereCounts = await pickShape(page, 'sphere');
      const poles = tiedGroups('sphere', sphereCounts);
      await page.mouse.move(a[0], a[1]);
      await frames(page);
      expect((await hook(page, 'surface')).hover).not.toBeNull();
      const pinsOnSphere = (await hook(page, 'surface')).pinsDeformed;
      const v2 = (await hook(page, 'surface')).volume!.volume;
      await drag(page, a, [a[0] + 50, a[1] - 50]);
      s = await hook(page, 'surface');
      expect(dist(s.lastDrag!.solved, s.lastDrag!.target), 'the drag lands on the sphere').toBeLessThan(1e-6 * size);
      expect(Math.abs(s.volume!.volume - v2) / v2, 'volume kept on the sphere').toBeLessThanOrEqual(1e-4);
      expect(dist(s.pinsDeformed, pinsOnSphere), 'the pin holds on the sphere').toBeLessThan(1e-6 * size);
      await expectTied(page, poles);
      await screenshot(page, 'shaped-surface-03-sphere-preserved');
    });
  });
});
