// Several objects in one scene, all bound to the one lattice: a built-in added beside the default teapot
// (the panel's "add to scene" and the model list), both in the outliner, the lattice re-fitted to both
// selected objects, one control point dragged with the mouse bends both, undo brings both back, and a
// reload restores the two-object scene with its edit.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { editorPerScenario, FIXTURES, READY_TIMEOUT, screenshot, STEP_TIMEOUT, waitForReady } from './harness.js';
import { clickButton, controller, download, hook } from './editorDriver.js';
import { readStoredRecord } from './savedState.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });
const scenario = editorPerScenario();

type Objects = Awaited<ReturnType<typeof objects>>;
const objects = (page: Page) => hook(page, 'sceneObjects');

async function dragPoint(page: Page, index: number, dx: number, dy: number): Promise<void> {
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let s = 1; s <= 5; s++) await page.mouse.move(x + (dx * s) / 5, y + (dy * s) / 5);
  await page.mouse.up();
}

function outlinerNames(page: Page): Promise<string[]> {
  return page.locator('.lw-outliner li .lw-object-name').allTextContents();
}

function moved(a: Objects, b: Objects, i: number): number {
  return Math.max(...a[i]!.bounds.map((v, c) => Math.abs(v - b[i]!.bounds[c]!)));
}

describe('several objects bound to one lattice', () => {
  it('adds a second built-in, bends both with one drag, undoes and reloads the scene', () => scenario(async ({ page }) => {
    // "add to scene", then the model list's sphere: beside the teapot, not in its place
    await (await controller(page, 'add to scene', 'Model')).locator('input').check();
    await (await controller(page, 'model', 'Model')).locator('select').selectOption('sphere');
    await expect.poll(async () => (await objects(page)).length, { timeout: STEP_TIMEOUT }).toBe(2);
    await expect.poll(() => outlinerNames(page), { timeout: STEP_TIMEOUT }).toEqual(['teapot', 'sphere']);
    const added = await objects(page);
    expect(added[1]!.bounds[0]).toBeGreaterThan(added[0]!.bounds[3]!); // the sphere sits right of the teapot

    // both selected in the outliner (click, Ctrl+click), Re-fit: the lattice holds both
    await page.locator('.lw-outliner li', { hasText: 'teapot' }).locator('.lw-object-name').click();
    await page.locator('.lw-outliner li', { hasText: 'sphere' }).locator('.lw-object-name').click({ modifiers: ['Control'] });
    await expect.poll(async () => (await objects(page)).map((o) => o.selected), { timeout: STEP_TIMEOUT }).toEqual([true, true]);
    const lattice0 = await hook(page, 'latticeJson');
    await clickButton(page, 'Re-fit', 'Lattice');
    await expect.poll(() => hook(page, 'latticeJson'), { timeout: STEP_TIMEOUT }).not.toBe(lattice0);
    const fitted = await objects(page);
    // an axis-aligned fit: its first and last control points are the box's corners, around both objects
    const count = await hook(page, 'controlPointCount');
    const [x0] = await hook(page, 'controlPoint', 0), [x1] = await hook(page, 'controlPoint', count - 1);
    expect(x0).toBeLessThanOrEqual(fitted[0]!.bounds[0]!);
    expect(x1).toBeGreaterThanOrEqual(fitted[1]!.bounds[3]!);

    // one drag of a top control point a third of the way along x (Bernstein: it pulls the whole box, the
    // teapot at its left most) bends both objects; point (i, j, k) = (1, 3, 2) of the 4×4×4 lattice
    await page.locator('#toolbar button', { hasText: 'Frame' }).click(); // the whole new lattice in view
    await dragPoint(page, 1 * 16 + 3 * 4 + 2, 0, -80);
    await expect.poll(async () => moved(await objects(page), fitted, 1), { timeout: STEP_TIMEOUT }).toBeGreaterThan(1e-3);
    const dragged = await objects(page);
    expect(moved(dragged, fitted, 0)).toBeGreaterThan(1e-3);
    const draggedLattice = await hook(page, 'latticeJson');
    await screenshot(page, 'scene-objects-dragged');

    // undo: both back where the re-fit left them; redo: both bent again
    await clickButton(page, 'Undo');
    await expect.poll(async () => moved(await objects(page), fitted, 1), { timeout: STEP_TIMEOUT }).toBeLessThan(1e-6);
    expect(moved(await objects(page), fitted, 0)).toBeLessThan(1e-6);
    await clickButton(page, 'Redo');
    await expect.poll(() => hook(page, 'latticeJson'), { timeout: STEP_TIMEOUT }).toBe(draggedLattice);

    // hide the sphere (one more undo step), wait for the autosave, reload: the same scene comes back
    await page.locator('.lw-outliner li', { hasText: 'sphere' }).locator('input[type=checkbox]').uncheck();
    await expect.poll(async () => (await objects(page)).map((o) => o.visible), { timeout: STEP_TIMEOUT }).toEqual([true, false]);
    await expect.poll(async () => ((await readStoredRecord(page, 'editor-state'))?.objects ?? []).map((o: { visible: boolean }) => o.visible),
      { timeout: STEP_TIMEOUT }).toEqual([true, false]);
    await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
    await waitForReady(page);
    await expect.poll(() => outlinerNames(page), { timeout: STEP_TIMEOUT }).toEqual(['teapot', 'sphere']);
    const back = await objects(page);
    expect(back.map((o) => o.visible)).toEqual([true, false]);
    expect(await hook(page, 'latticeJson')).toBe(draggedLattice);
    expect(moved(back, dragged, 0)).toBeLessThan(1e-6);
    expect(moved(back, dragged, 1)).toBeLessThan(1e-6);
    // the saved history came back too: undo shows the sphere again
    await clickButton(page, 'Undo');
    await expect.poll(async () => (await objects(page)).map((o) => o.visible), { timeout: STEP_TIMEOUT }).toEqual([true, true]);
    await screenshot(page, 'scene-objects-reloaded');
  }));

  it('a file dropped with Shift joins the scene; removing it is one undo step; Export selected writes it alone', () => scenario(async ({ page }) => {
    const bytes = [...await readFile(join(FIXTURES, 'icosphere.obj'))];
    await page.evaluate((b) => {
      const data = new DataTransfer();
      data.items.add(new File([new Uint8Array(b)], 'icosphere.obj'));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true, shiftKey: true }));
    }, bytes);
    await expect.poll(() => outlinerNames(page), { timeout: STEP_TIMEOUT * 2 }).toEqual(['teapot', 'icosphere']);
    const two = await objects(page);
    expect(two[1]!.selected).toBe(true); // the added object is selected
    // Export selected: the icosphere alone, as OBJ (its own file deformed through src/io)
    await (await controller(page, 'object format', 'Objects')).locator('select').selectOption('obj');
    const file = await download(page, 'Export selected', 'Objects');
    expect(file.name).toBe('icosphere-deformed.obj');
    const vertexLines = file.bytes.toString('utf8').split('\n').filter((l) => l.startsWith('v ')).length;
    expect(vertexLines).toBe(Buffer.from(bytes).toString('utf8').split('\n').filter((l) => l.startsWith('v ')).length);

    await page.getByRole('button', { name: 'Remove icosphere', exact: true }).click();
    await expect.poll(() => outlinerNames(page), { timeout: STEP_TIMEOUT }).toEqual(['teapot']);
    expect(await page.getByRole('button', { name: 'Remove teapot', exact: true }).isDisabled()).toBe(true); // the last one stays
    await clickButton(page, 'Undo');
    await expect.poll(() => outlinerNames(page), { timeout: STEP_TIMEOUT }).toEqual(['teapot', 'icosphere']);
    expect((await objects(page)).map((o) => o.vertices)).toEqual(two.map((o) => o.vertices));
    await clickButton(page, 'Redo');
    await expect.poll(() => outlinerNames(page), { timeout: STEP_TIMEOUT }).toEqual(['teapot']);
    await screenshot(page, 'scene-objects-removed');
  }));
});
