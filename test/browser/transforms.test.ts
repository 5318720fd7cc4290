// Blender-style transforms driven as a person does: modal G/R/S with constraints and typed amounts,
// cancel, proportional editing, locks, numpad views + ortho, the axis widget, the 3D cursor, and the
// rotate/scale gizmo modes. One page for all scenarios (each leaves the selection empty).
import { afterAll, beforeAll, beforeEach, describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { parseLattice } from '../../src/core/index.js';
import { falloffWeight } from '../../src/app/pointEdit/falloff.js';
import { screenshot, startEditorHarness, type EditorHarness, type EditorPage } from './harness.js';
import { controller, hook } from './editorDriver.js';
import { inside, latticeScreenBox, panelBox } from './measure.js';

vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

let harness: EditorHarness;
let editor: EditorPage;
let page: Page;

beforeAll(async () => {
  harness = await startEditorHarness();
  editor = await harness.open();
  page = editor.page;
});

// a failed scenario must not leave a transform running or points selected for the next
beforeEach(async () => {
  if (await headerText()) await page.keyboard.press('Escape');
  await selectNone();
});

afterAll(async () => {
  await editor?.close();
  await harness?.close();
});

/** Control points on screen clear of the panel and the axis widget, farthest from the lattice centre first. */
async function outlyingPoints(): Promise<number[]> {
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

async function clickPoint(i: number, shift = false): Promise<[number, number]> {
  const [x, y] = await hook(page, 'controlPointToScreen', i);
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.click(x, y);
  if (shift) await page.keyboard.up('Shift');
  await page.waitForFunction((j) => (window as any).__latticework.selection().includes(j), i, { polling: 50 });
  return [x, y];
}

async function selectNone(): Promise<void> {
  await page.keyboard.press('Alt+KeyA');
  await page.waitForFunction(() => (window as any).__latticework.selection().length === 0, undefined, { polling: 50 });
}

async function headerText(): Promise<string | null> {
  return page.evaluate(() => {
    const h = document.getElementById('modal-header');
    return h && !h.hidden ? h.textContent : null;
  });
}

async function typeKeys(keys: string[]): Promise<void> {
  for (const k of keys) await page.keyboard.press(k);
}

describe('transforms the way artists know them', () => {
  it('G, mouse, X, 0.5, Enter moves the point exactly 0.5 along x as one undo step; Esc and right-click restore exactly', async () => {
    const [i] = await outlyingPoints();
    const [x, y] = await clickPoint(i!);
    const before = await hook(page, 'controlPoint', i!);
    const labelBefore = await hook(page, 'undoLabel');
    await page.keyboard.press('KeyG');
    await page.mouse.move(x + 40, y + 25, { steps: 4 });
    const moving = await hook(page, 'controlPoint', i!);
    expect(Math.hypot(moving[0] - before[0], moving[1] - before[1], moving[2] - before[2]), 'the point follows the mouse').toBeGreaterThan(1e-3);
    await typeKeys(['KeyX', 'Digit0', 'Period', 'Digit5']);
    expect(await headerText()).toMatch(/Grab along X \(world\).*0\.5/);
    await screenshot(page, 'transforms-01-grab-x-typed');
    await page.keyboard.press('Enter');
    const after = await hook(page, 'controlPoint', i!);
    expect(after).toEqual([before[0] + 0.5, before[1], before[2]]);
    expect(await hook(page, 'undoLabel')).toBe('Grab points');
    expect(await headerText()).toBeNull();

    // minus and backspace: G Y - 2 Backspace 3 -> -0.3? no: "-3" -> typed -3; then Esc cancels exactly
    const committed = await hook(page, 'latticeJson');
    await page.keyboard.press('KeyG');
    await page.mouse.move(x - 30, y + 60, { steps: 3 });
    await typeKeys(['KeyY', 'Minus', 'Digit2', 'Backspace', 'Digit3']);
    expect(await headerText()).toMatch(/\[-3\|\]/);
    const typed = await hook(page, 'controlPoint', i!);
    expect(typed[1]).toBeCloseTo(after[1] - 3, 12);
    await page.keyboard.press('Escape');
    expect(await hook(page, 'controlPoint', i!)).toEqual(after);
    expect(await hook(page, 'latticeJson')).toBe(committed);
    expect(await hook(page, 'undoLabel')).toBe('Grab points');

    // right-click cancels too (and no context menu / pan)
    await page.keyboard.press('KeyR');
    await page.mouse.move(x + 80, y - 40, { steps: 3 });
    // a single point rotates about itself (the median is the point): it stays, up to rounding
    (await hook(page, 'controlPoint', i!)).forEach((v, c) => expect(v).toBeCloseTo(after[c]!, 12));
    await page.keyboard.press('KeyS');
    await page.mouse.click(x + 10, y + 90, { button: 'right' });
    expect(await hook(page, 'controlPoint', i!)).toEqual(after);
    expect(await hook(page, 'latticeJson')).toBe(committed);

    await page.keyboard.press('Control+KeyZ');
    await page.waitForFunction((j) => (window as any).__latticework.undoLabel() !== 'Grab points', undefined, { polling: 50 });
    expect(await hook(page, 'controlPoint', i!)).toEqual(before);
    expect(labelBefore).toBe(await hook(page, 'undoLabel'));
    await selectNone();
  });

  it('S 2 Enter doubles the spacing of two points about their median; R Z 90 turns them a quarter about z', async () => {
    const [a, b] = await outlyingPoints();
    await clickPoint(a!);
    const [x, y] = await clickPoint(b!, true);
    const pa = await hook(page, 'controlPoint', a!), pb = await hook(page, 'controlPoint', b!);
    await page.mouse.move(x + 20, y + 20);
    await typeKeys(['KeyS', 'Digit2', 'Enter']);
    const qa = await hook(page, 'controlPoint', a!), qb = await hook(page, 'controlPoint', b!);
    for (let c = 0; c < 3; c++) {
      const mid = (pa[c]! + pb[c]!) / 2;
      expect(qa[c]! - mid).toBeCloseTo(2 * (pa[c]! - mid), 9);
      expect(qb[c]! - mid).toBeCloseTo(2 * (pb[c]! - mid), 9);
    }
    expect(await hook(page, 'undoLabel')).toBe('Scale points');
    await typeKeys(['KeyR', 'KeyZ', 'Digit9', 'Digit0', 'Enter']);
    const ra = await hook(page, 'controlPoint', a!);
    const mid = [(qa[0]! + qb[0]!) / 2, (qa[1]! + qb[1]!) / 2, (qa[2]! + qb[2]!) / 2];
    // +90° about +z: (dx, dy) -> (-dy, dx)
    expect(ra[0] - mid[0]!).toBeCloseTo(-(qa[1]! - mid[1]!), 9);
    expect(ra[1] - mid[1]!).toBeCloseTo(qa[0]! - mid[0]!, 9);
    expect(ra[2]).toBeCloseTo(qa[2]!, 9);
    await page.keyboard.press('Control+KeyZ');
    await page.keyboard.press('Control+KeyZ');
    await page.waitForFunction(() => (window as any).__latticework.undoLabel() !== 'Scale points' && (window as any).__latticework.undoLabel() !== 'Rotate points', undefined, { polling: 50 });
    expect(await hook(page, 'controlPoint', a!)).toEqual(pa);
    await selectNone();
  });

  it('proportional grab (O) pulls the neighbours by the smooth falloff of their rest distance; the circle shows the radius', async () => {
    const [i] = await outlyingPoints();
    const [x, y] = await clickPoint(i!);
    const lattice = parseLattice(await hook(page, 'latticeJson'));
    const before = Array.from(lattice.points);
    await page.keyboard.press('KeyO');
    await page.keyboard.press('KeyG');
    await page.mouse.move(x + 30, y + 10, { steps: 3 });
    const circle = await page.evaluate(() => {
      const c = document.getElementById('falloff-circle')!;
      return { hidden: c.hidden, width: c.getBoundingClientRect().width };
    });
    expect(circle.hidden).toBe(false);
    expect(circle.width).toBeGreaterThan(10);
    const radiusOf = async () => Number(/r=([0-9.]+)/.exec((await headerText()) ?? '')?.[1]);
    const r0 = await radiusOf();
    await page.keyboard.press('BracketRight');
    expect(await radiusOf()).toBeCloseTo(r0 * 1.15, 2);
    await page.mouse.wheel(0, 100); // wheel down: smaller (and no zoom)
    expect(await radiusOf()).toBeCloseTo(r0, 2);
    await typeKeys(['KeyX', 'Digit0', 'Period', 'Digit5']);
    await screenshot(page, 'transforms-02-proportional');
    await page.keyboard.press('Enter');
    const size = Math.max(...lattice.frame.axes.map((a) => Math.hypot(...a)));
    const radius = size / 3;
    const ri = lattice.restPoint(i!);
    let neighbours = 0;
    for (let j = 0; j < lattice.count; j++) {
      const rj = lattice.restPoint(j);
      const w = j === i ? 1 : falloffWeight('smooth', Math.hypot(rj[0] - ri[0], rj[1] - ri[1], rj[2] - ri[2]) / radius);
      const p = await hook(page, 'controlPoint', j);
      expect(p[0] - before[3 * j]!, `point ${j} x`).toBeCloseTo(0.5 * w, 9);
      expect(p[1]).toBe(before[3 * j + 1]);
      if (j !== i && w > 0) neighbours++;
    }
    expect(neighbours, 'neighbours inside the radius').toBeGreaterThan(0);
    await page.keyboard.press('KeyO');
    await page.keyboard.press('Control+KeyZ');
    await page.waitForFunction(() => (window as any).__latticework.undoLabel() !== 'Grab points', undefined, { polling: 50 });
    await selectNone();
  });

  it('a locked axis (Alt+X) does not move under a modal grab or numeric entry (no undo step for the no-op); locks are undoable', async () => {
    const [i] = await outlyingPoints();
    const [x, y] = await clickPoint(i!);
    const before = await hook(page, 'controlPoint', i!);
    await page.keyboard.press('Alt+KeyX');
    await page.waitForFunction(() => (window as any).__latticework.locks() !== '', undefined, { polling: 50 });
    expect(await hook(page, 'undoLabel')).toBe('Lock x');
    await page.keyboard.press('KeyG');
    await page.mouse.move(x + 60, y - 50, { steps: 4 });
    await page.keyboard.press('Enter');
    const after = await hook(page, 'controlPoint', i!);
    expect(after[0]).toBe(before[0]);
    expect(Math.hypot(after[1] - before[1], after[2] - before[2]), 'the free axes moved').toBeGreaterThan(1e-3);
    const json = await hook(page, 'latticeJson');
    await typeKeys(['KeyG', 'KeyX', 'Digit1', 'Enter']);
    expect(await hook(page, 'latticeJson'), 'a move along a locked axis changes nothing').toBe(json);
    await page.evaluate(() => (window as any).__latticework.moveControlPoints([(window as any).__latticework.selection()[0]], [0.25, 0, 0]));
    expect(await hook(page, 'latticeJson'), 'numeric entry respects the lock').toBe(json);
    await selectNone(); // the gizmo would hide the point: show the lock colour unselected
    await screenshot(page, 'transforms-03-locked');
    await page.keyboard.press('Control+KeyZ');
    await page.waitForFunction(() => (window as any).__latticework.undoLabel() === 'Lock x', undefined, { polling: 50 });
    await page.keyboard.press('Control+KeyZ');
    await page.waitForFunction(() => (window as any).__latticework.locks() === '', undefined, { polling: 50 });
    expect(await hook(page, 'controlPoint', i!)).toEqual(before);
    await selectNone();
  });

  it('rotate/scale gizmo modes (E, T): dragging a selected point moves it; a click on it records no undo step', async () => {
    const [i] = await outlyingPoints();
    const [x, y] = await clickPoint(i!);
    for (const key of ['KeyE', 'KeyT']) {
      await page.keyboard.press(key);
      const label = await hook(page, 'undoLabel');
      const json = await hook(page, 'latticeJson');
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.up();
      expect(await hook(page, 'undoLabel'), `${key}: a click is no edit`).toBe(label);
      expect(await hook(page, 'latticeJson')).toBe(json);
      const before = await hook(page, 'controlPoint', i!);
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + 15, y + 8, { steps: 2 });
      await page.mouse.move(x + 40, y + 25, { steps: 3 });
      await page.mouse.up();
      const after = await hook(page, 'controlPoint', i!);
      expect(Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]), `${key}: the point moved`).toBeGreaterThan(1e-3);
      expect(await hook(page, 'undoLabel')).toBe('Move points');
      await page.keyboard.press('Control+KeyZ');
      await page.waitForFunction((b) => JSON.stringify((window as any).__latticework.controlPoint(b[0])) === JSON.stringify(b[1]), [i!, before] as const, { polling: 50 });
    }
    await page.keyboard.press('KeyW');
    await selectNone();
  });

  it('Shift+right-click on a point puts the 3D cursor there; the cursor pivot scales about it', async () => {
    const [a, b] = await outlyingPoints();
    const [ax, ay] = await hook(page, 'controlPointToScreen', a!);
    await page.keyboard.down('Shift');
    await page.mouse.click(ax, ay, { button: 'right' });
    await page.keyboard.up('Shift');
    const pa = await hook(page, 'controlPoint', a!);
    expect(await hook(page, 'cursor')).toEqual(pa);
    expect(await hook(page, 'selection')).toEqual([]);
    await clickPoint(b!);
    const pb = await hook(page, 'controlPoint', b!);
    // the panel's pivot dropdown (Transform folder)
    const ctl = await controller(page, 'pivot', 'Transform');
    await ctl.locator('select').selectOption('cursor');
    await page.mouse.move(ax + 5, ay + 5);
    await typeKeys(['KeyS', 'Digit0', 'Period', 'Digit5', 'Enter']);
    const qb = await hook(page, 'controlPoint', b!);
    for (let c = 0; c < 3; c++) expect(qb[c]!).toBeCloseTo(pa[c]! + 0.5 * (pb[c]! - pa[c]!), 9);
    await screenshot(page, 'transforms-04-cursor-pivot');
    await ctl.locator('select').selectOption('median');
    await page.keyboard.press('Control+KeyZ');
    await page.waitForFunction(() => (window as any).__latticework.undoLabel() !== 'Scale points', undefined, { polling: 50 });
    await selectNone();
  });

  it('Ctrl while grabbing snaps to 0.1 steps; F frames the selected point (the orbit target moves onto it)', async () => {
    const [i] = await outlyingPoints();
    const [x, y] = await clickPoint(i!);
    const before = await hook(page, 'controlPoint', i!);
    await page.keyboard.press('KeyG');
    await page.keyboard.press('KeyX');
    await page.keyboard.down('Control');
    await page.mouse.move(x + 37, y + 3, { steps: 3 });
    const snapped = await hook(page, 'controlPoint', i!);
    await page.keyboard.up('Control');
    await page.keyboard.press('Escape');
    const d = snapped[0] - before[0];
    expect(Math.abs(d), 'the grab moved').toBeGreaterThan(0.05);
    expect(Math.abs(d / 0.1 - Math.round(d / 0.1)), `${d} is a multiple of 0.1`).toBeLessThan(1e-9);
    expect(await hook(page, 'controlPoint', i!)).toEqual(before);
    await page.keyboard.press('KeyF');
    const cam = await hook(page, 'camera');
    cam.target.forEach((v, k) => expect(v).toBeCloseTo(before[k]!, 9));
    await screenshot(page, 'transforms-07-framed');
  });

  it('numpad 1 / Ctrl+1 / 3 / 7 give front / back / right / top views, 5 toggles ortho, the axis widget clicks to a view', async () => {
    const near = (v: number[], w: number[]) => v.every((x, k) => Math.abs(x - w[k]!) < 1e-3);
    await page.mouse.move(300, 400);
    await page.keyboard.press('KeyF'); // nothing selected: frames the whole lattice
    expect(await page.locator('#message').textContent()).toMatch(/Framed the lattice/);
    await page.keyboard.press('Numpad1');
    expect(near((await hook(page, 'camera')).direction, [0, 0, -1])).toBe(true);
    await page.keyboard.press('Control+Numpad1');
    expect(near((await hook(page, 'camera')).direction, [0, 0, 1])).toBe(true);
    await page.keyboard.press('Numpad3');
    expect(near((await hook(page, 'camera')).direction, [-1, 0, 0])).toBe(true);
    await page.keyboard.press('Numpad7');
    expect(near((await hook(page, 'camera')).direction, [0, -1, 0])).toBe(true);
    await page.keyboard.press('Numpad1');
    await page.keyboard.press('Numpad5');
    const cam = await hook(page, 'camera');
    expect(cam.orthographic).toBe(true);
    expect(near(cam.direction, [0, 0, -1])).toBe(true);
    // in an orthographic front view, lattice points that differ only in z land on the same pixel
    const box = await latticeScreenBox(page);
    expect(box.width).toBeGreaterThan(100);
    await screenshot(page, 'transforms-05-front-ortho');
    const widget = await page.evaluate(() => {
      const r = document.getElementById('view-cube')!.getBoundingClientRect();
      return { x: r.left, y: r.top, width: r.width, height: r.height };
    });
    const panel = await panelBox(page);
    expect(widget.x + widget.width, 'the axis widget is left of the panel').toBeLessThanOrEqual(panel!.x);
    // front view: +X points right, at the widget's right edge
    await page.mouse.click(widget.x + widget.width - 12, widget.y + widget.height / 2);
    expect(near((await hook(page, 'camera')).direction, [-1, 0, 0])).toBe(true);
    await page.keyboard.press('Numpad5');
    expect((await hook(page, 'camera')).orthographic).toBe(false);
    await screenshot(page, 'transforms-06-right-persp');
    // at 1024×640 the widget still sits left of the panel, inside the canvas
    await page.setViewportSize({ width: 1024, height: 640 });
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
    const small = await page.evaluate(() => document.getElementById('view-cube')!.getBoundingClientRect().toJSON());
    const smallPanel = await panelBox(page);
    expect(small.right).toBeLessThanOrEqual(smallPanel!.x);
    expect(small.left).toBeGreaterThan(0);
    await screenshot(page, 'transforms-09-1024');
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.keyboard.press('Shift+Slash');
    await screenshot(page, 'transforms-08-help');
    await page.keyboard.press('Escape');
    expect(editor.errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });
});
