// The editor for artists (issue 8: "Never losing work", "A panel that explains itself", the truncated-GLB
// message): one page, the scenarios in order, driven with the mouse and keys as a person would.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { FIXTURES, READY_TIMEOUT, screenshot, startEditorHarness, waitForReady, type EditorHarness, type EditorPage } from './harness.js';
import { controller, hook, waitForModelChange } from './editorDriver.js';
import { readSavedState } from './savedState.js';

vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

let harness: EditorHarness;
let editor: EditorPage;
let page: Page;
beforeAll(async () => {
  harness = await startEditorHarness();
  editor = await harness.open();
  page = editor.page;
});
afterAll(async () => {
  await editor?.close();
  await harness?.close();
});

const ui = () => hook(page, 'ui');
type Rect = { left: number; top: number; right: number; bottom: number; width: number; height: number };
const rect = (selector: string): Promise<Rect> => page.locator(selector).first().evaluate((el) => {
  const r = el.getBoundingClientRect();
  return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
});
const toolbarButton = (name: string) => page.locator('#toolbar').getByRole('button', { name, exact: true });
const until = (fn: string, arg?: unknown) => page.waitForFunction(fn, arg, { polling: 50, timeout: 60_000 });

/** Every toolbar button and every panel folder title inside the window (or the scroll cue saying more). */
async function expectReachable(size: { width: number; height: number }, name: string): Promise<void> {
  await page.setViewportSize(size);
  await until(`document.getElementById('viewport').clientWidth === document.getElementById('app').clientWidth`);
  const canvas = await rect('#viewport');
  const side = await rect('#side');
  const bar = await rect('#toolbar');
  expect(canvas.right, 'the panel column is beside the canvas, not over it').toBeLessThanOrEqual(side.left + 0.5);
  expect(canvas.top, 'the toolbar is above the canvas').toBeGreaterThanOrEqual(bar.bottom - 0.5);
  expect(canvas.width).toBeGreaterThan(size.width * 0.6);
  const buttons = await page.locator('#toolbar button').evaluateAll((els) => els.map((e) => {
    const r = e.getBoundingClientRect();
    return { name: e.getAttribute('aria-label') ?? e.textContent, right: r.right, bottom: r.bottom, width: r.width };
  }));
  for (const b of buttons) {
    expect(b.width, `${b.name} is drawn`).toBeGreaterThan(10);
    expect(b.right, `${b.name} is inside the window`).toBeLessThanOrEqual(size.width);
    expect(b.bottom, `${b.name} is inside the window`).toBeLessThanOrEqual(size.height);
  }
  for (const file of ['Import…', 'Export OBJ', 'Export GLB', 'Save lattice', 'Load lattice…', 'Undo', 'Move', 'Rotate', 'Scale', 'Select all', 'Box select']) {
    expect(await toolbarButton(file).count(), `toolbar has ${file}`).toBe(1);
  }
  // the panel: the folder titles are on screen, or the cue says there is more below
  const folders = await page.locator('#panel .lil-title').evaluateAll((els) => els.map((e) => ({ text: e.textContent, bottom: e.getBoundingClientRect().bottom })));
  const hidden = folders.filter((f) => f.bottom > size.height);
  const cueVisible = await page.locator('#scroll-cue').isVisible();
  if (hidden.length > 0) expect(cueVisible, `folders ${hidden.map((f) => f.text).join(', ')} below the fold need the cue`).toBe(true);
  await screenshot(page, `ew-layout-${name}`);
}

describe('a panel that explains itself', () => {
  it('everything is reachable at 1280x800 and 1024x640: toolbar on top, panel beside the canvas', async () => {
    await expectReachable({ width: 1280, height: 800 }, '1280x800');
    await expectReachable({ width: 1024, height: 640 }, '1024x640');
    // the cue scrolls the panel
    const scroll = page.locator('#panel-scroll');
    if (await page.locator('#scroll-cue').isVisible()) {
      await page.locator('#scroll-cue').click();
      await until(`document.getElementById('panel-scroll').scrollTop > 0`);
      await scroll.evaluate((el) => { el.scrollTop = 0; });
    }
    await page.setViewportSize({ width: 1280, height: 800 });
  });
});

async function inputOf(label: string, folder?: string) {
  return (await controller(page, label, folder)).locator('input, select').first();
}

describe('labels, messages, hover, grid', () => {
  it('labels use one vocabulary, the centre fields are blank with no selection and never show -0.000, tooltips explain', async () => {
    const names = (await page.locator('#panel .lil-name').allTextContents()).map((t) => t.trim());
    expect(names).not.toContain('Select row x');
    expect(names).not.toContain('Frame model');
    for (const n of ['Select row along i', 'Select row along j', 'Select row along k', 'Select plane i', 'Select plane j', 'Select plane k',
      'centre x', 'centre y', 'centre z', 'Frame lattice (F)', 'basis i']) expect(names, n).toContain(n);
    for (const n of ['eval spans', 'outside', 'padding']) {
      expect(await (await controller(page, n)).getAttribute('title'), `tooltip of ${n}`).toMatch(/\w{4,}.*\w{4,}/);
    }
    const cx = await inputOf('centre x');
    expect(await cx.inputValue()).toBe('');
    expect(await cx.isDisabled()).toBe(true);
    // a person clicks a point: the fields show where the selection is
    const [x, y] = await hook(page, 'controlPointToScreen', 21);
    await page.mouse.click(x, y);
    await until(`window.__latticework.selection().length === 1`);
    for (const axis of ['x', 'y', 'z']) {
      const v = await (await inputOf(`centre ${axis}`)).inputValue();
      expect(v, `centre ${axis}`).toMatch(/^-?\d+(\.\d{1,3})?$/);
      expect(v, `centre ${axis}`).not.toMatch(/^-0(\.0*)?$/);
    }
    await screenshot(page, 'ew-labels-selection');
    await toolbarButton('Select none').click();
    await until(`window.__latticework.selection().length === 0`);
    expect(await (await inputOf('centre y')).inputValue(), 'no stale value after select none').toBe('');
    const stats = page.locator('#stats');
    expect(await stats.textContent()).toMatch(/^[\d,]+ vertices · \d+ control points · [\d.]+ ms per frame( · (GPU|CPU) deform)?( · (open mesh|volume .+))?( · lattice vol ×[\d.]+)?$/);
    expect(await stats.getAttribute('title')).toMatch(/render .* ms/);
  });

  it('after B, a rectangle started on the message still selects; the checkbox and the toolbar show box mode', async () => {
    const canvas = await rect('#viewport');
    await page.mouse.move(canvas.left + canvas.width / 2, canvas.top + canvas.height - 5);
    await page.keyboard.press('b');
    await until(`window.__latticework.ui().boxMode === true`);
    expect(await (await inputOf('box select (B)')).isChecked()).toBe(true);
    expect(await toolbarButton('Box select').getAttribute('aria-pressed')).toBe('true');
    const m = await rect('#message');
    expect(m.height).toBeGreaterThan(0);
    await screenshot(page, 'ew-box-mode-message');
    await page.mouse.move(m.left + 12, m.top + m.height / 2);
    await page.mouse.down();
    await page.mouse.move(canvas.left + canvas.width * 0.55, canvas.top + canvas.height * 0.6, { steps: 6 });
    await page.mouse.up();
    await until(`window.__latticework.selection().length > 0`);
    expect((await ui()).boxMode).toBe(false);
    expect(await page.locator('#message').textContent(), 'the box prompt leaves with the mode').not.toMatch(/^Box select/);
    expect(await (await inputOf('box select (B)')).isChecked()).toBe(false);
    expect(await toolbarButton('Box select').getAttribute('aria-pressed')).toBe('false');
    // Escape leaves B mode, and the checkbox follows
    await page.mouse.move(canvas.left + canvas.width / 2, canvas.top + canvas.height - 5);
    await page.keyboard.press('b');
    await until(`window.__latticework.ui().boxMode === true`);
    await page.keyboard.press('Escape');
    await until(`window.__latticework.ui().boxMode === false`);
    expect(await (await inputOf('box select (B)')).isChecked()).toBe(false);
    await toolbarButton('Select none').click();
  });

  it('the floor grid is under the model, not under the lattice', async () => {
    const u = await ui();
    expect(Math.abs(u.gridY - u.modelMinY)).toBeLessThan(1e-6);
    expect(u.gridY).toBeGreaterThan(u.latticeMinY + 1e-3);
  });

  it('hovering a point shows the vertices it moves; leaving the canvas clears the hover; B-spline is local', async () => {
    const hoverDots = async (index: number) => {
      const [x, y] = await hook(page, 'controlPointToScreen', index);
      await page.mouse.move(x, y, { steps: 3 });
      await until(`window.__latticework.ui().hover === ${index} && window.__latticework.ui().influenceDots > 0`);
      return (await ui()).influenceDots;
    };
    const bernstein = await hoverDots(21);
    await screenshot(page, 'ew-hover-influence-bernstein');
    const side = await rect('#side');
    await page.mouse.move(side.left + side.width / 2, side.top + 40, { steps: 4 });
    await until(`window.__latticework.ui().hover === -1 && window.__latticework.ui().influenceDots === 0`);

    await (await controller(page, 'Use B-spline (local)')).locator('button').click();
    await until(`window.__latticework.controlPointCount() === 216 && /bspline/.test(window.__latticework.latticeJson())`);
    expect([JSON.parse(await hook(page, 'latticeJson')).basis].flat()).toEqual(expect.arrayContaining(['bspline']));
    expect(JSON.stringify(JSON.parse(await hook(page, 'latticeJson')).basis)).not.toMatch(/bernstein/);
    // an inner point of the 6x6x6 B-spline lattice, i=2 j=2 k=2
    const local = await hoverDots(2 + 2 * 6 + 2 * 36);
    await screenshot(page, 'ew-hover-influence-bspline');
    expect(local).toBeLessThan(bernstein * 0.8);
    await page.mouse.move(side.left + side.width / 2, side.top + 40, { steps: 4 });
    // back to the seed's default for what follows
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await until(`window.__latticework.controlPointCount() === 64 && !/bspline/.test(window.__latticework.latticeJson())`);
  });
});

describe('never losing work', () => {
  const modelSelect = async () => (await controller(page, 'model', 'Model')).locator('select');

  it('the model dropdown always leads to what is on screen, imported files included', async () => {
    const info = await hook(page, 'modelInfo');
    await page.setInputFiles('#file-input', join(FIXTURES, 'two-meshes.glb'));
    await waitForModelChange(page, info);
    expect(await (await modelSelect()).inputValue()).toBe('two-meshes.glb');
    await (await modelSelect()).selectOption('torus-knot');
    await until(`window.__latticework.modelInfo().name === 'torus-knot'`);
    expect(await (await modelSelect()).inputValue()).toBe('torus-knot');
    await (await modelSelect()).selectOption('two-meshes.glb');
    await until(`window.__latticework.modelInfo().name === 'two-meshes.glb'`);
    expect(await (await modelSelect()).inputValue()).toBe('two-meshes.glb');
    expect((await ui()).importedModels).toEqual(['two-meshes.glb']);
    await screenshot(page, 'ew-imported-in-list');
  });

  it('a truncated GLB says it is truncated and names the file; the model stays', async () => {
    const whole = readFileSync(join(FIXTURES, 'two-meshes.glb'));
    await page.setInputFiles('#file-input', { name: 'scene.glb', mimeType: 'model/gltf-binary', buffer: whole.subarray(0, Math.floor(whole.length * 0.6)) });
    await until(`/scene\\.glb: the GLB file is truncated/.test(document.getElementById('message').textContent)`);
    expect(await page.locator('#message').getAttribute('class')).toMatch(/error/);
    expect((await hook(page, 'modelInfo')).name).toBe('two-meshes.glb');
    await screenshot(page, 'ew-truncated-glb');
  });

  it('"New" asks first (in-page dialog), is one undo step, and Ctrl+Z brings the work back', async () => {
    await toolbarButton('New').click();
    const dialog = page.locator('dialog.confirm');
    await dialog.waitFor({ state: 'visible' });
    await screenshot(page, 'ew-new-confirm');
    // keys belong to the dialog: A does not select all behind it, Ctrl+Z does not undo
    const undoBefore = (await ui()).undoLabel;
    await page.keyboard.press('a');
    await page.keyboard.press('Control+z');
    expect(await hook(page, 'selection')).toEqual([]);
    expect((await ui()).undoLabel).toBe(undoBefore);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await dialog.waitFor({ state: 'detached' });
    expect((await hook(page, 'modelInfo')).name).toBe('two-meshes.glb');
    await toolbarButton('New').click();
    await dialog.getByRole('button', { name: 'New', exact: true }).click();
    await until(`window.__latticework.modelInfo().name === 'teapot'`);
    expect((await ui()).undoLabel).toBe('New');
    await page.keyboard.press('Control+z');
    await until(`window.__latticework.modelInfo().name === 'two-meshes.glb'`);
    expect((await ui()).redoLabel).toBe('New');
  });

  it('a reload keeps the undo history, the camera and the imported-model list', async () => {
    const beforeEdit = await hook(page, 'latticeJson');
    await hook(page, 'moveControlPoints', [5], [0.2, 0.1, 0]);
    const edited = await hook(page, 'latticeJson');
    // orbit with the mouse from an empty corner of the canvas
    const canvas = await rect('#viewport');
    await page.mouse.move(canvas.left + 30, canvas.bottom - 30);
    await page.mouse.down();
    await page.mouse.move(canvas.left + 130, canvas.bottom - 60, { steps: 8 });
    await page.mouse.up();
    const before = await ui();
    expect(before.undoLabel).toBe('Move points');
    const saved = async () => page.evaluate(() => new Promise<{ lattice?: string; camera?: { position: number[] }; history?: { done: unknown[] } }>((ok) => {
      const open = indexedDB.open('latticework');
      open.onsuccess = () => {
        const get = open.result.transaction('latticework').objectStore('latticework').get('editor-state');
        get.onsuccess = () => { open.result.close(); ok(get.result ?? {}); };
      };
    }));
    await expect.poll(async () => {
      const s = await saved();
      return s.lattice === edited && JSON.stringify(s.camera?.position) === JSON.stringify(before.camera.position) && (s.history?.done.length ?? 0) > 0;
    }, { timeout: 20_000, interval: 200 }).toBe(true);
    const record = await saved();
    expect(JSON.stringify(record.history).length, 'history stored as diffs, not snapshots').toBeLessThan(20 * edited.length);

    await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
    await waitForReady(page);
    const after = await ui();
    expect(await hook(page, 'latticeJson')).toBe(edited);
    after.camera.position.forEach((v, i) => expect(v).toBeCloseTo(before.camera.position[i]!, 6));
    after.camera.target.forEach((v, i) => expect(v).toBeCloseTo(before.camera.target[i]!, 6));
    expect(after.importedModels).toEqual(['two-meshes.glb']);
    expect(after.undoLabel).toBe('Move points');
    expect(await (await modelSelect()).inputValue()).toBe('two-meshes.glb');
    await screenshot(page, 'ew-after-reload');
    await page.keyboard.press('Control+z');
    await until(`window.__latticework.latticeJson() === ${JSON.stringify(beforeEdit)}`);
    await page.keyboard.press('Control+z');
    await until(`window.__latticework.modelInfo().name === 'torus-knot'`);
    await page.keyboard.press('Control+Shift+z');
    await until(`window.__latticework.modelInfo().name === 'two-meshes.glb'`);
  });

  it('"Remove from list" takes an imported model off the list (the teapot replaces it on screen)', async () => {
    await (await controller(page, 'Remove from list')).locator('button').click();
    await until(`window.__latticework.modelInfo().name === 'teapot'`);
    expect((await ui()).importedModels).toEqual([]);
    const options = await (await modelSelect()).locator('option').allTextContents();
    expect(options).not.toContain('two-meshes.glb');
    expect(editor.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });
});
