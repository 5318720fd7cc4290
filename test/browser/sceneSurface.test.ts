// The surface tool and pins in a two-object scene (issue 18, part 3): two spheres side by side under one
// lattice, a pin (P) on the first, a surface drag on the second with the mouse; the drag lands under the
// cursor, the pin holds, the picked point is the second sphere's; a hidden sphere is not picked; removing
// the second sphere takes its pin and leaves the first one's.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, screenshot, STEP_TIMEOUT } from './harness.js';
import { hook } from './editorDriver.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });
const scenario = editorPerScenario();

type Vec3 = [number, number, number];
const dist = (a: number[], b: number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
const inBox = (p: number[], b: number[], slack: number) => [0, 1, 2].every((c) => p[c]! >= b[c]! - slack && p[c]! <= b[c + 3]! + slack);

async function frames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
}

/** Screen point of a spot on the camera-facing side of an object's box: its centre, raised by `up` of its height. */
async function spotOn(page: Page, bounds: number[], up: number): Promise<[number, number]> {
  const centre: Vec3 = [(bounds[0]! + bounds[3]!) / 2, (bounds[1]! + bounds[4]!) / 2 + up * (bounds[4]! - bounds[1]!), (bounds[2]! + bounds[5]!) / 2];
  return hook(page, 'worldToScreen', centre) as Promise<[number, number]>;
}

describe('surface tool and pins with several objects', () => {
  it('pins a point on the first object and drags the second one by its surface', () => scenario(async ({ page }) => {
    await hook(page, 'setModel', 'sphere');
    await hook(page, 'addObjects', 'sphere', 1);
    await expect.poll(async () => (await hook(page, 'sceneObjects')).length, { timeout: STEP_TIMEOUT }).toBe(2);
    await hook(page, 'refitScene'); // one lattice around both, both in view
    await frames(page);
    const rest = await hook(page, 'sceneObjects');
    const [first, second] = [rest[0]!.bounds, rest[1]!.bounds];
    const size = Math.max(second[3]! - first[0]!, second[4]! - first[1]!);

    // D: the surface tool; P over the first sphere pins a point of the first sphere
    const onFirst = await spotOn(page, first, 0.1);
    await page.mouse.move(onFirst[0] + 5, onFirst[1] + 5);
    await page.keyboard.press('d');
    await page.mouse.move(onFirst[0], onFirst[1]); // the hover follows the pointer
    await frames(page);
    await screenshot(page, 'scene-surface-hover');
    let s = await hook(page, 'surface');
    expect(s.mode).toBe(true);
    expect(s.hover, 'the first sphere under the cursor').not.toBeNull();
    expect(inBox(s.hover!.rest, first, 1e-6 * size)).toBe(true);
    await page.keyboard.press('p');
    s = await hook(page, 'surface');
    expect(s.pins.length).toBe(3);
    expect(inBox(s.pins, first, 1e-6 * size), 'the pin is on the first sphere').toBe(true);
    const pinBefore = s.pinsDeformed;

    // a drag that starts on the second sphere moves the second sphere's point under the cursor
    const from = await spotOn(page, second, 0.2);
    await page.mouse.move(from[0], from[1]);
    await frames(page);
    s = await hook(page, 'surface');
    expect(s.hover, 'the second sphere under the cursor').not.toBeNull();
    expect(inBox(s.hover!.rest, second, 1e-6 * size)).toBe(true);
    const to: [number, number] = [from[0] + 40, from[1] - 60];
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(from[0] + ((to[0] - from[0]) * i) / 6, from[1] + ((to[1] - from[1]) * i) / 6);
    await page.mouse.up();
    await frames(page);
    s = await hook(page, 'surface');
    expect(s.lastDrag).not.toBeNull();
    expect(inBox(s.lastDrag!.rest, second, 1e-6 * size), 'the dragged point is the second sphere\'s').toBe(true);
    expect(dist(s.lastDrag!.solved, s.lastDrag!.target), 'solved point = drag target').toBeLessThan(1e-6 * size);
    const [tx, ty] = await hook(page, 'worldToScreen', s.lastDrag!.target as Vec3);
    expect(Math.hypot(tx - to[0], ty - to[1]), 'target under the cursor').toBeLessThan(1.5);
    expect(dist(s.pinsDeformed, pinBefore), 'the pin on the first sphere holds').toBeLessThan(1e-6 * size);
    const dragged = await hook(page, 'sceneObjects');
    const movedBy = (i: number) => Math.max(...dragged[i]!.bounds.map((v, c) => Math.abs(v - rest[i]!.bounds[c]!)));
    expect(movedBy(1), 'the second sphere bends').toBeGreaterThan(1e-3 * size);
    // the outliner shows each sphere's own volume: the second, bent, differs from the first
    const volumes = (await hook(page, 'surface')).volume!.objects!;
    expect(volumes.map((v) => v.closed)).toEqual([true, true]);
    const texts = () => page.locator('.lw-outliner li .lw-object-volume').allTextContents();
    await expect.poll(async () => (await texts()).length, { timeout: STEP_TIMEOUT }).toBe(2);
    for (const [i, text] of (await texts()).entries()) {
      const m = /^([0-9.]+) \(([+−])([0-9.]+)%\)$/.exec(text);
      expect(m, text).not.toBeNull();
      expect(Number(m![1])).toBeCloseTo(volumes[i]!.volume, 3);
    }
    expect(Math.abs(volumes[1]!.volume - volumes[0]!.volume) / volumes[0]!.volume, 'the bent sphere\'s volume is its own').toBeGreaterThan(1e-3);
    await screenshot(page, 'scene-surface-dragged');

    // a pin on the second sphere too; hidden, the second sphere is not picked (the ray goes through it)
    const firstPin = s.pins;
    await page.mouse.move(from[0] - 10, from[1] + 20);
    await frames(page);
    await page.keyboard.press('p');
    s = await hook(page, 'surface');
    expect(s.pins.length).toBe(6);
    expect(inBox(s.pins.slice(3), second, 1e-6 * size), 'the second pin is on the second sphere').toBe(true);
    const objectsList = await hook(page, 'sceneObjects');
    const secondRow = page.locator(`.lw-outliner li[data-object-id="${objectsList[1]!.id}"]`);
    await secondRow.locator('input[type=checkbox]').uncheck();
    await expect.poll(async () => (await hook(page, 'sceneObjects'))[1]!.visible, { timeout: STEP_TIMEOUT }).toBe(false);
    await page.mouse.move(from[0] + 1, from[1]);
    await frames(page);
    expect((await hook(page, 'surface')).hover, 'nothing to pick where the hidden sphere is').toBeNull();
    await secondRow.locator('input[type=checkbox]').check();

    // removing the second sphere takes its pin and leaves the first one's
    await page.getByRole('button', { name: `Remove ${objectsList[1]!.name}`, exact: true }).click();
    await expect.poll(async () => (await hook(page, 'sceneObjects')).length, { timeout: STEP_TIMEOUT }).toBe(1);
    await expect.poll(async () => (await hook(page, 'surface')).pins, { timeout: STEP_TIMEOUT }).toEqual(firstPin);
    await screenshot(page, 'scene-surface-removed');
    // undo brings the sphere and its pin back
    await page.keyboard.press('Control+z');
    await expect.poll(async () => (await hook(page, 'sceneObjects')).length, { timeout: STEP_TIMEOUT }).toBe(2);
    await expect.poll(async () => (await hook(page, 'surface')).pins.length, { timeout: STEP_TIMEOUT }).toBe(6);
  }));
});
