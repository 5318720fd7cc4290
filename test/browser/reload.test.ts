// Scenario 9: a reload restores the autosaved state: lattice, built-in model, and an imported file.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { FIXTURES, screenshot, startEditorHarness, waitForReady, READY_TIMEOUT, type EditorHarness } from './harness.js';
import { hook, snapshot, waitForModelChange } from './editorDriver.js';
import { waitForSavedState } from './savedState.js';
import { decodePng, pixelStats } from './png.js';
import { sizeOf } from './measure.js';
import { maxAbsDifference } from '../assets/pointSets.js';
import type { Page } from 'playwright-core';

// Software WebGL on a loaded 2-core machine: each scenario gets minutes, not the default 30 s.
vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

let harness: EditorHarness;
beforeAll(async () => { harness = await startEditorHarness(); });
afterAll(async () => { await harness?.close(); });

async function reloadAndCompare(page: Page, before: Awaited<ReturnType<typeof snapshot>>, scenario: string): Promise<void> {
  await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
  await waitForReady(page);
  const after = await snapshot(page);
  expect(after.info).toEqual(before.info);
  expect(JSON.parse(after.lattice)).toEqual(JSON.parse(before.lattice));
  expect(maxAbsDifference(after.positions, before.positions)).toBeLessThanOrEqual(1e-6 * sizeOf(before.positions));
  expect(pixelStats(decodePng(await screenshot(page, scenario))).fraction).toBeGreaterThan(0.03);
}

describe('reload', () => {
  it('9. restores a deformed built-in model, then a deformed imported file', async () => {
    const editor = await harness.open();
    try {
      const { page } = editor;
      const start = await hook(page, 'modelInfo');
      await hook(page, 'setModel', start.name === 'torus-knot' ? 'cylinder' : 'torus-knot');
      await hook(page, 'moveControlPoints', [21, 22], [0.25, 0.3, -0.1]);
      const builtin = await snapshot(page);
      expect(await waitForSavedState(page, { lattice: builtin.lattice }), 'autosave of the deformed built-in model').toBe(true);
      await reloadAndCompare(page, builtin, '09-reload-builtin');

      const info = await hook(page, 'modelInfo');
      await page.setInputFiles('#file-input', join(FIXTURES, 'cone-binary.stl'));
      await waitForModelChange(page, info);
      await hook(page, 'moveControlPoints', [42], [-0.3, 0.2, 0.2]);
      const imported = await snapshot(page);
      expect(await waitForSavedState(page, { lattice: imported.lattice, modelName: imported.info.name }),
        'autosave of the imported file').toBe(true);
      await reloadAndCompare(page, imported, '09-reload-imported');
      expect(editor.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
    } finally {
      await editor.close();
    }
  });
});
