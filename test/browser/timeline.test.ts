// The timeline strip driven as a person drives it: keys with K, poses by dragging control points,
// scrubbing and dragging keys with the mouse, Space / arrows, Delete key, undo, reload, animated GLB export.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import type { Download, Page } from 'playwright-core';
import { FIXTURES, screenshot, startEditorHarness, waitForReady, READY_TIMEOUT, STEP_TIMEOUT, type EditorHarness, type EditorPage } from './harness.js';
import { hook, typeInto, waitForMessage, waitForModelChange } from './editorDriver.js';

vi.setConfig({ testTimeout: 240_000, hookTimeout: 180_000 });

type Probe = import('../../src/app/testHook.js').TimelineProbe;

/** Calls window.__latticework.timeline.<method>(...args) in the page. */
function probe<K extends keyof Probe>(page: Page, method: K, ...args: Parameters<Probe[K]>): Promise<Awaited<ReturnType<Probe[K]>>> {
  return page.evaluate(async ([m, a]) => {
    const t = (window as unknown as { __latticework: { timeline: Record<string, (...x: unknown[]) => unknown> } }).__latticework.timeline;
    return await t[m](...a);
  }, [method, args] as [string, unknown[]]) as never;
}

async function clickTrack(page: Page, time: number): Promise<void> {
  const [x, y] = await probe(page, 'trackPoint', time);
  await page.mouse.click(x, y + 14); // below the diamonds: a scrub, not a press on a key
}

/** Drags control point `index` by (dx, dy) px with the mouse (one undo step). */
async function dragPoint(page: Page, index: number, dx: number, dy: number): Promise<void> {
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let s = 1; s <= 5; s++) await page.mouse.move(x + (dx * s) / 5, y + (dy * s) / 5);
  await page.mouse.up();
}

async function layout(page: Page): Promise<{ canvas: DOMRect; timeline: DOMRect; panel: DOMRect; w: number; h: number }> {
  return page.evaluate(() => {
    const r = (sel: string) => document.querySelector(sel)!.getBoundingClientRect().toJSON() as DOMRect;
    return { canvas: r('#viewport'), timeline: r('#timeline'), panel: r('#side'), w: innerWidth, h: innerHeight };
  });
}

function expectNoOverlap(l: Awaited<ReturnType<typeof layout>>): void {
  expect(l.timeline.bottom).toBeLessThanOrEqual(l.h + 0.5);
  expect(l.timeline.height).toBeGreaterThan(40);
  expect(l.canvas.bottom, 'the canvas ends above the timeline').toBeLessThanOrEqual(l.timeline.top + 0.5);
  expect(l.panel.bottom, 'the panel ends above the timeline').toBeLessThanOrEqual(l.timeline.top + 0.5);
  expect(l.canvas.right, 'the canvas ends left of the panel column').toBeLessThanOrEqual(l.panel.left + 0.5);
  expect(l.canvas.width).toBeGreaterThan(l.w / 2);
}

const validator = createRequire(import.meta.url)('gltf-validator') as { validateBytes(data: Uint8Array, options?: object): Promise<{ issues: { numErrors: number; messages: { code: string; message: string }[] } }> };

/** Clicks the strip's animated export and returns the GLB bytes. */
async function exportAnimated(page: Page): Promise<{ name: string; bytes: Buffer }> {
  const [file]: [Download, void] = await Promise.all([
    page.waitForEvent('download', { timeout: STEP_TIMEOUT * 2 }),
    page.click('#timeline button[data-action="export"]'),
  ]);
  return { name: file.suggestedFilename(), bytes: await readFile(await file.path()) };
}

const maxDiff = (a: number[], b: number[]) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i]!)), a.length === b.length ? 0 : Infinity);

describe('timeline', () => {
  let harness: EditorHarness;
  let editor: EditorPage;
  let page: Page;
  let pose0: number[], pose1: number[];

  beforeAll(async () => {
    harness = await startEditorHarness();
    editor = await harness.open();
    page = editor.page;
  });
  afterAll(async () => {
    await editor?.close();
    await harness?.close();
  });

  it('shows the strip under the view at 1280×800, overlapping neither the canvas nor the panel', async () => {
    expectNoOverlap(await layout(page));
    await screenshot(page, 'timeline-01-empty');
  });

  it('K keys a pose at 0; a dragged point at 1 s is not keyed until K; scrubbing to 0.5 s gives poseAt (linear)', async () => {
    pose0 = await probe(page, 'latticePoints');
    await page.keyboard.press('k');
    expect(await probe(page, 'keyTimes')).toEqual([0]);
    await clickTrack(page, 1);
    expect(await probe(page, 'time')).toBeCloseTo(1, 9);
    await dragPoint(page, 63, 60, -50);
    await waitForMessage(page, /Not keyed/);
    await dragPoint(page, 0, -40, 30);
    pose1 = await probe(page, 'latticePoints');
    expect(maxDiff(pose1, pose0)).toBeGreaterThan(1e-3);
    await page.keyboard.press('i'); // I keys too (Blender's insert keyframe)
    expect(await probe(page, 'keyTimes')).toEqual([0, 1]);

    await clickTrack(page, 0.5);
    expect(await probe(page, 'time')).toBeCloseTo(0.5, 9);
    const live = await probe(page, 'latticePoints');
    expect(maxDiff(live, await probe(page, 'poseAt', 0.5))).toBeLessThan(1e-12);
    // linear: the middle is the average of the two keys (an independent reference)
    expect(maxDiff(live, pose0.map((v, i) => (v + pose1[i]!) / 2))).toBeLessThan(1e-9);
    // the model follows the lattice
    const deformed = await hook(page, 'deformedPositions');
    const expected = await hook(page, 'expectedPositions');
    expect(maxDiff(deformed, expected)).toBeLessThan(1e-4);
    await screenshot(page, 'timeline-02-two-keys-scrubbed');
  });

  it('→ / ← step one frame (1/fps); Space plays (the playhead advances) and pauses', async () => {
    await page.keyboard.press('ArrowRight');
    expect(await probe(page, 'time')).toBeCloseTo(0.5 + 1 / 24, 9);
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    expect(await probe(page, 'time')).toBeCloseTo(0.5 - 1 / 24, 9);
    const before = await probe(page, 'time');
    await page.keyboard.press('Space');
    expect(await probe(page, 'playing')).toBe(true);
    await page.waitForFunction((t0) => Math.abs((window as unknown as { __latticework: { timeline: Probe } }).__latticework.timeline.time() - t0) > 0.05,
      before, { timeout: STEP_TIMEOUT, polling: 50 });
    await page.waitForFunction(() => /ms\/frame/.test(document.querySelector('#timeline .tl-frame-ms')?.textContent ?? ''), undefined, { timeout: STEP_TIMEOUT });
    await page.waitForFunction(() => /frame \d+\.\d ms/.test(document.querySelector('#stats')?.textContent ?? ''), undefined, { timeout: STEP_TIMEOUT });
    await screenshot(page, 'timeline-03-playing');
    await page.keyboard.press('Space');
    expect(await probe(page, 'playing')).toBe(false);
    const t = await probe(page, 'time');
    expect(t).toBeGreaterThanOrEqual(0);
    expect(t).toBeLessThanOrEqual(1);
    // paused on a frame, showing the pose there
    expect(maxDiff(await probe(page, 'latticePoints'), await probe(page, 'poseAt', t))).toBeLessThan(1e-12);
  });

  it('drags a key in time; deletes it with the button; undo brings it back', async () => {
    const [x, y] = await probe(page, 'trackPoint', 1);
    const [x2] = await probe(page, 'trackPoint', 1.5);
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let s = 1; s <= 6; s++) await page.mouse.move(x + ((x2 - x) * s) / 6, y);
    await page.mouse.up();
    expect(await probe(page, 'keyTimes')).toEqual([0, 1.5]);
    await clickTrack(page, 1.5);
    expect(maxDiff(await probe(page, 'latticePoints'), pose1)).toBeLessThan(1e-12); // the key kept its pose

    await page.mouse.click(x2, y); // select the diamond
    await page.click('#timeline button[data-action="delete"]');
    expect(await probe(page, 'keyTimes')).toEqual([0]);
    await page.keyboard.press('Control+z');
    await page.waitForFunction(() => (window as unknown as { __latticework: { timeline: Probe } }).__latticework.timeline.keyTimes().length === 2,
      undefined, { timeout: STEP_TIMEOUT });
    expect(await probe(page, 'keyTimes')).toEqual([0, 1.5]);
  });

  it('auto-key: an edit between keys inserts a key at the playhead; the keys survive a resolution change', async () => {
    await page.click('#timeline input[data-toggle="autokey"]');
    await clickTrack(page, 0.75);
    await dragPoint(page, 21, 30, 30);
    expect(await probe(page, 'keyTimes')).toEqual([0, 0.75, 1.5]);
    await typeInto(page, 'nx', '5', 'Lattice');
    await page.waitForFunction(() => (window as unknown as { __latticework: { controlPointCount(): number } }).__latticework.controlPointCount() === 80,
      undefined, { timeout: STEP_TIMEOUT });
    expect(await probe(page, 'keyTimes')).toEqual([0, 0.75, 1.5]);
    expect((await probe(page, 'poseAt', 1.5)).length).toBe(80 * 3);
    await page.keyboard.press('Control+z');
    await page.waitForFunction(() => (window as unknown as { __latticework: { controlPointCount(): number } }).__latticework.controlPointCount() === 64,
      undefined, { timeout: STEP_TIMEOUT });
    expect((await probe(page, 'poseAt', 1.5)).length).toBe(64 * 3);
    await page.click('#timeline input[data-toggle="autokey"]');
  });

  it('exports an animated GLB that GLTFLoader loads with one morph target per key', async () => {
    const { name, bytes } = await exportAnimated(page);
    expect(name).toMatch(/-animated\.glb$/);
    const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 20 });
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages)).toBe(0);
    const info = await probe(page, 'gltfInfo', [...bytes]);
    const keys = (await probe(page, 'keyTimes')).length;
    expect(info.meshes).toBeGreaterThan(0);
    expect(info.morphTargets.every((n) => n === keys)).toBe(true);
    expect(info.animations).toHaveLength(1);
    expect(info.animations[0]!.tracks).toBeGreaterThan(0);
    expect(info.animations[0]!.duration).toBeCloseTo(1.5, 5);
  });

  it('a reload keeps the animation (autosave)', async () => {
    const keys = await probe(page, 'keyTimes');
    await page.waitForFunction(() => new Promise<boolean>((resolve) => {
      const open = indexedDB.open('latticework');
      open.onerror = () => resolve(false);
      open.onsuccess = () => {
        const db = open.result;
        if (!db.objectStoreNames.contains('latticework')) { db.close(); resolve(false); return; }
        const get = db.transaction('latticework', 'readonly').objectStore('latticework').get('editor-state');
        get.onsuccess = () => { db.close(); resolve(typeof (get.result as { animation?: unknown } | undefined)?.animation === 'string'); };
        get.onerror = () => { db.close(); resolve(false); };
      };
    }), undefined, { timeout: STEP_TIMEOUT, polling: 250 });
    await page.waitForTimeout(800); // the debounced autosave of the last step (300 ms) lands
    await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
    await waitForReady(page);
    expect(await probe(page, 'keyTimes')).toEqual(keys);
    expect(await probe(page, 'documentHasAnimation')).toBe(true);
  });

  it('onion skin ghosts the neighbour keys; the layout holds at 1024×640', async () => {
    await page.setViewportSize({ width: 1024, height: 640 });
    await clickTrack(page, 1);
    await page.click('#timeline input[data-toggle="onion"]');
    expect(await probe(page, 'onionVisible')).toBe(2);
    const l = await layout(page);
    expectNoOverlap(l);
    // every bar control is inside the strip (nothing cut off at this width)
    const right = await page.evaluate(() => Math.max(...[...document.querySelectorAll('#timeline .tl-bar > *:not([hidden])')].map((e) => e.getBoundingClientRect().right)));
    expect(right).toBeLessThanOrEqual(l.w);
    await screenshot(page, 'timeline-04-onion-1024');
  });

  it('an imported GLB starts without an animation and exports through its own bytes with one target per key', async () => {
    const before = await hook(page, 'modelInfo');
    await page.setInputFiles('#file-input', join(FIXTURES, 'two-meshes.glb'));
    await waitForModelChange(page, before);
    expect(await probe(page, 'keyTimes')).toEqual([]);
    await page.keyboard.press('k');
    await clickTrack(page, 0.5);
    await dragPoint(page, 63, 50, -40);
    await page.keyboard.press('k');
    expect(await probe(page, 'keyTimes')).toEqual([0, 0.5]);
    const { name, bytes } = await exportAnimated(page);
    expect(name).toBe('two-meshes-animated.glb');
    const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 20 });
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages)).toBe(0);
    const info = await probe(page, 'gltfInfo', [...bytes]);
    expect(info.meshes).toBe(2);
    expect(info.morphTargets).toEqual([2, 2]);
    expect(info.animations[0]!.duration).toBeCloseTo(0.5, 5);
    await screenshot(page, 'timeline-05-imported-glb');
  });

  it('Save anim writes the animation file; Load anim puts it back exactly; a broken file is refused naming the field', async () => {
    const [file]: [Download, void] = await Promise.all([
      page.waitForEvent('download', { timeout: STEP_TIMEOUT }),
      page.click('#timeline button[data-action="save"]'),
    ]);
    expect(file.suggestedFilename()).toBe('animation.json');
    const text = await readFile(await file.path(), 'utf8');
    const saved = JSON.parse(text) as { format: string; keys: { time: number; points: number[][] }[] };
    expect(saved.format).toBe('latticework/animation');
    expect(saved.keys.map((k) => k.time)).toEqual([0, 0.5]);

    await typeInto(page, 'nx', '5', 'Lattice');
    await page.waitForFunction(() => (window as unknown as { __latticework: { controlPointCount(): number } }).__latticework.controlPointCount() === 80,
      undefined, { timeout: STEP_TIMEOUT });
    const input = page.locator('#timeline input[type="file"]');
    await input.setInputFiles({ name: 'animation.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await waitForMessage(page, /Loaded animation\.json: 2 keys/);
    expect(await hook(page, 'controlPointCount')).toBe(64);
    expect(await probe(page, 'keyTimes')).toEqual([0, 0.5]);
    expect(maxDiff(await probe(page, 'poseAt', 0.5), saved.keys[1]!.points.flat())).toBeLessThan(1e-12);

    const broken = JSON.parse(text) as { keys: { time: unknown }[] };
    broken.keys[1]!.time = 'soon';
    await input.setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(broken)) });
    const m = await waitForMessage(page, /broken\.json/);
    expect(m.isError).toBe(true);
    expect(m.text).toMatch(/keys\[1\]\.time/);
    expect(await probe(page, 'keyTimes')).toEqual([0, 0.5]);
    expect(editor.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });
});
