// Tool settings survive a reload: proportional editing (on, falloff, radius), pivot, 3D cursor, gizmo axes
// and gizmo mode come back in the panel and the toolbar, and a grab after the reload pulls the neighbours
// with the restored falloff and radius. None of them is an undo step.
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { parseLattice } from '../../src/core/index.js';
import { falloffWeight } from '../../src/app/pointEdit/falloff.js';
import { READY_TIMEOUT, screenshot, startEditorHarness, waitForReady, type EditorHarness } from './harness.js';
import { controller, hook, typeInto } from './editorDriver.js';
import { inside, latticeScreenBox, panelBox } from './measure.js';

vi.setConfig({ testTimeout: 240_000, hookTimeout: 180_000 });

let harness: EditorHarness;
beforeAll(async () => { harness = await startEditorHarness(); });
afterAll(async () => { await harness?.close(); });

/** Control points on screen clear of the panel, farthest from the lattice centre first. */
async function outlyingPoints(page: Page): Promise<number[]> {
  const box = await latticeScreenBox(page);
  const panel = await panelBox(page);
  const n = await hook(page, 'controlPointCount');
  const scored: [number, number][] = [];
  for (let i = 0; i < n; i++) {
    const p = await hook(page, 'controlPointToScreen', i);
    if (panel && inside(p, { x: panel.x - 30, y: panel.y - 30, width: panel.width + 60, height: panel.height + 60 })) continue;
    if (p[0] < 20 || p[1] < 120 || p[1] > 760) continue;
    scored.push([i, Math.hypot(p[0] - box.centre[0], p[1] - box.centre[1])]);
  }
  return scored.sort((a, b) => b[1] - a[1]).map(([i]) => i);
}

/** The saved record's tool settings (settings.tools), or undefined. */
function savedTools(page: Page): Promise<any> {
  return page.evaluate(async () => {
    const dbs = await indexedDB.databases();
    if (!dbs.some((d) => d.name === 'latticework')) return undefined;
    return new Promise((resolve) => {
      const open = indexedDB.open('latticework');
      open.onerror = () => resolve(undefined);
      open.onsuccess = () => {
        const db = open.result;
        if (!db.objectStoreNames.contains('latticework')) { db.close(); resolve(undefined); return; }
        const get = db.transaction('latticework', 'readonly').objectStore('latticework').get('editor-state');
        get.onsuccess = () => { db.close(); resolve((get.result as any)?.settings?.tools); };
        get.onerror = () => { db.close(); resolve(undefined); };
      };
    });
  });
}

async function panelValues(page: Page) {
  const value = async (label: string, selector: string) =>
    (await controller(page, label, 'Transform')).locator(selector).first().evaluate((el) =>
      (el as HTMLInputElement).type === 'checkbox' ? (el as HTMLInputElement).checked : (el as HTMLInputElement).value);
  return {
    proportional: await value('proportional (O)', 'input'),
    falloff: await value('falloff', 'select'),
    radius: Number(await value('falloff radius', 'input')),
    pivot: await value('pivot', 'select'),
    axes: await value('gizmo axes', 'select'),
  };
}

describe('tool settings survive a reload', () => {
  it('proportional (linear, a set radius), 3D cursor pivot, local axes and the scale gizmo come back, and a grab uses them', async () => {
    const editor = await harness.open();
    try {
      const { page } = editor;
      const historyBefore = await hook(page, 'undoLabel');
      // a radius past one lattice spacing (size / 3), so neighbours feel it; 3 decimals as the panel shows
      const start = parseLattice(await hook(page, 'latticeJson'));
      const RADIUS = Math.round(0.45 * Math.max(...start.frame.axes.map((v) => Math.hypot(...v))) * 1000) / 1000;
      const [a, i] = await outlyingPoints(page);
      // the 3D cursor on point a (Shift+right-click)
      const [ax, ay] = await hook(page, 'controlPointToScreen', a!);
      await page.keyboard.down('Shift');
      await page.mouse.click(ax, ay, { button: 'right' });
      await page.keyboard.up('Shift');
      const cursor = await hook(page, 'cursor');
      expect(cursor).toEqual(await hook(page, 'controlPoint', a!));
      // the panel's Transform folder, as a person sets it
      await (await controller(page, 'proportional (O)', 'Transform')).locator('input').check();
      await (await controller(page, 'falloff', 'Transform')).locator('select').selectOption('linear');
      await typeInto(page, 'falloff radius', String(RADIUS), 'Transform');
      await (await controller(page, 'pivot', 'Transform')).locator('select').selectOption('cursor');
      await (await controller(page, 'gizmo axes', 'Transform')).locator('select').selectOption('local');
      await page.locator('#toolbar').getByRole('button', { name: 'Scale', exact: true }).click();
      // tool settings are not undo steps
      expect(await hook(page, 'undoLabel')).toBe(historyBefore);

      const expected = { proportional: true, falloff: 'linear', radius: RADIUS, pivot: 'cursor', orientation: 'local' };
      const deadline = Date.now() + 20_000;
      let saved: any;
      while (Date.now() < deadline) {
        saved = await savedTools(page);
        if (saved?.gizmoMode === 'scale' && saved?.transform?.orientation === 'local') break;
        await page.waitForTimeout(200); // poll interval of a condition wait
      }
      expect(saved).toEqual({ transform: expected, cursor, gizmoMode: 'scale' });

      await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
      await waitForReady(page);
      expect(await panelValues(page)).toEqual({ proportional: true, falloff: 'linear', radius: RADIUS, pivot: 'cursor', axes: 'local' });
      expect(await page.locator('#toolbar').getByRole('button', { name: 'Scale', exact: true }).getAttribute('aria-pressed')).toBe('true');
      expect(await page.locator('#toolbar').getByRole('button', { name: 'Move', exact: true }).getAttribute('aria-pressed')).toBe('false');
      expect(await hook(page, 'cursor')).toEqual(cursor);
      await screenshot(page, 'tool-settings-reload');

      // behaviour: G X 0.5 Enter on point i pulls its neighbours by linear(d / radius)
      const lattice = parseLattice(await hook(page, 'latticeJson'));
      const before = Array.from(lattice.points);
      const [x, y] = await hook(page, 'controlPointToScreen', i!);
      await page.mouse.click(x, y);
      await page.waitForFunction((j) => (window as any).__latticework.selection().includes(j), i, { polling: 50 });
      for (const k of ['KeyG', 'KeyX', 'Digit0', 'Period', 'Digit5', 'Enter']) await page.keyboard.press(k);
      await page.waitForFunction(() => (window as any).__latticework.undoLabel() === 'Grab points', undefined, { polling: 50 });
      const ri = lattice.restPoint(i!);
      let neighbours = 0;
      for (let j = 0; j < lattice.count; j++) {
        const rj = lattice.restPoint(j);
        const w = j === i ? 1 : falloffWeight('linear', Math.hypot(rj[0] - ri[0], rj[1] - ri[1], rj[2] - ri[2]) / RADIUS);
        const p = await hook(page, 'controlPoint', j);
        expect(p[0] - before[3 * j]!, `point ${j} x`).toBeCloseTo(0.5 * w, 9);
        if (j !== i && w > 0) neighbours++;
      }
      expect(neighbours, 'neighbours inside the restored radius').toBeGreaterThan(0);
      expect(editor.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
    } finally {
      await editor.close();
    }
  });
});
