// Several lattices and an object's modifier stack, by mouse: a scene of two objects (teapot A, sphere B)
// bound to lattice 1; a second lattice added around B (B's stack becomes [1, 2]); a control point of each
// lattice dragged; B's stack reordered; undo; reload. At every step each object's deformed vertices are
// checked against the composed reference: the stack's lattices applied in order by Lattice.evaluate.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { parseLattice, type Lattice, type Vec3 } from '../../src/core/index.js';
import { editorPerScenario, READY_TIMEOUT, screenshot, STEP_TIMEOUT, waitForReady } from './harness.js';
import { clickButton, hook, waitForMessage } from './editorDriver.js';
import { readStoredRecord } from './savedState.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });
const scenario = editorPerScenario();

type Stacks = Awaited<ReturnType<typeof stacks>>;
const stacks = (page: Page) => hook(page, 'latticeStacks');

async function dragPoint(page: Page, index: number, dx: number, dy: number): Promise<void> {
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let s = 1; s <= 5; s++) await page.mouse.move(x + (dx * s) / 5, y + (dy * s) / 5);
  await page.mouse.up();
}

/** Worst distance, over every object, between its deformed vertices and its stack applied by hand. */
function stackError(s: Stacks): number {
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

/** How far object `i` moved from its rest shape (largest coordinate change). */
function bent(s: Stacks, i: number): number {
  const o = s.objects[i]!;
  return Math.max(...o.deformed.map((v, k) => Math.abs(v - o.rest[k]!)));
}

const TOL = 1e-4;

describe('several lattices and the modifier stack', () => {
  it('adds a lattice around B, drags both lattices, reorders B\'s stack, undoes and reloads: every vertex is the composed stack', () => scenario(async ({ page }) => {
    await hook(page, 'addObjects', 'sphere', 1);
    await expect.poll(async () => (await stacks(page)).objects.length, { timeout: STEP_TIMEOUT }).toBe(2);
    await hook(page, 'refitScene'); // lattice 1 around both
    const backend = await hook(page, 'backend');
    expect(backend, 'the default backend: one lattice deforms in the shader').toBe('gpu');
    // the one-lattice case: no lattice stack shown, one lattice listed
    expect(await page.locator('.lw-stack').count()).toBe(0);
    await expect.poll(() => page.locator('.lw-lattice-list li').count(), { timeout: STEP_TIMEOUT }).toBe(1);

    // B (the sphere) selected in the outliner, "Add lattice": fitted around B, in B's stack after lattice 1, active
    await page.locator('.lw-outliner > li', { hasText: 'sphere' }).locator('.lw-object-name').click();
    await page.getByRole('button', { name: 'Add lattice', exact: true }).click();
    await waitForMessage(page, /the scene deforms on the CPU/);
    await expect.poll(async () => (await stacks(page)).objects.map((o) => o.stack), { timeout: STEP_TIMEOUT }).toEqual([['L1'], ['L1', 'L2']]);
    const added = await stacks(page);
    expect(added.active).toBe('L2');
    expect(await hook(page, 'backend')).toBe('cpu'); // a stacked scene deforms on the CPU
    await expect.poll(() => page.locator('.lw-stack').count(), { timeout: STEP_TIMEOUT }).toBe(2);
    await page.locator('#toolbar button', { hasText: 'Frame' }).click();

    // drag a top control point of lattice 2 (active): B bends, A (not bound to 2) stays at rest
    await dragPoint(page, 1 * 16 + 3 * 4 + 2, 30, -70);
    await expect.poll(async () => bent(await stacks(page), 1), { timeout: STEP_TIMEOUT }).toBeGreaterThan(1e-3);
    let now = await stacks(page);
    expect(bent(now, 0)).toBeLessThan(1e-6);
    expect(stackError(now)).toBeLessThan(TOL);

    // make lattice 1 active by its name, drag one of its points: both bend, B by 2 after 1
    await page.locator('.lw-lattice-list li', { hasText: 'Lattice' }).first().locator('.lw-object-name').click();
    await expect.poll(async () => (await stacks(page)).active, { timeout: STEP_TIMEOUT }).toBe('L1');
    const before1 = (await stacks(page)).lattices[0]!.json;
    await dragPoint(page, 2 * 16 + 3 * 4 + 1, -40, -60);
    await expect.poll(async () => (await stacks(page)).lattices[0]!.json, { timeout: STEP_TIMEOUT }).not.toBe(before1);
    now = await stacks(page);
    expect(bent(now, 0)).toBeGreaterThan(1e-3);
    expect(stackError(now)).toBeLessThan(TOL);
    const dragged = now;
    await screenshot(page, 'lattice-stack-dragged');

    // B's stack reordered: lattice 2 up, so B is 1∘2 now (another shape), still the composed reference
    await page.getByRole('button', { name: "Move Lattice 2 up in sphere's stack", exact: true }).click();
    await expect.poll(async () => (await stacks(page)).objects[1]!.stack, { timeout: STEP_TIMEOUT }).toEqual(['L2', 'L1']);
    now = await stacks(page);
    expect(stackError(now)).toBeLessThan(TOL);
    const moved = Math.max(...now.objects[1]!.deformed.map((v, k) => Math.abs(v - dragged.objects[1]!.deformed[k]!)));
    expect(moved).toBeGreaterThan(1e-4);
    await screenshot(page, 'lattice-stack-reordered');

    // undo: B's stack back to [1, 2], the shape as dragged
    await clickButton(page, 'Undo');
    await expect.poll(async () => (await stacks(page)).objects[1]!.stack, { timeout: STEP_TIMEOUT }).toEqual(['L1', 'L2']);
    now = await stacks(page);
    expect(stackError(now)).toBeLessThan(TOL);
    expect(now.lattices.map((l) => l.json)).toEqual(dragged.lattices.map((l) => l.json));

    // reload: the autosave brings both lattices, the active one and the stacks back
    await expect.poll(async () => ((await readStoredRecord(page, 'editor-state'))?.objects ?? []).map((o: { stack?: string[] }) => o.stack),
      { timeout: STEP_TIMEOUT }).toEqual([['L1'], ['L1', 'L2']]);
    await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
    await waitForReady(page);
    await expect.poll(async () => (await stacks(page)).objects.map((o) => o.stack), { timeout: STEP_TIMEOUT }).toEqual([['L1'], ['L1', 'L2']]);
    const back = await stacks(page);
    expect(back.active).toBe('L1');
    expect(back.lattices.map((l) => l.json)).toEqual(dragged.lattices.map((l) => l.json));
    expect(stackError(back)).toBeLessThan(TOL);
    expect(await hook(page, 'backend')).toBe('cpu');
    // the saved history came back too: undo again takes lattice 1's drag back
    await clickButton(page, 'Undo');
    await expect.poll(async () => (await stacks(page)).lattices[0]!.json, { timeout: STEP_TIMEOUT }).toBe(before1);
    expect(stackError(await stacks(page))).toBeLessThan(TOL);
    await screenshot(page, 'lattice-stack-reloaded');

    // deleting lattice 2: the stacks drop it, the scene is the one-lattice case again (its backend back)
    await page.getByRole('button', { name: 'Delete Lattice 2', exact: true }).click();
    await expect.poll(async () => (await stacks(page)).objects.map((o) => o.stack), { timeout: STEP_TIMEOUT }).toEqual([['L1'], ['L1']]);
    expect(stackError(await stacks(page))).toBeLessThan(TOL);
    expect(await hook(page, 'backend')).toBe(backend);
    expect(await page.locator('.lw-stack').count()).toBe(0);
  }));
});
