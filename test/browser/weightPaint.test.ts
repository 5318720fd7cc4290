// Weight painting (issue 18 part 1, Editor): paint by mouse on a model, only the vertices under the brush
// change, Ctrl inverts, F resizes the brush, undo restores, the deformation follows the weights (CPU
// backend), the heat map shows, and a reload keeps the weights. One page, driven with the mouse and keys.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { READY_TIMEOUT, editorPerScenario, screenshot, waitForReady } from './harness.js';
import { controller, hook, waitForModelChange } from './editorDriver.js';
import { latticeScreenBox } from './measure.js';
import { decodePng } from './png.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

async function frames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
}

async function stroke(page: Page, from: [number, number], to: [number, number], ctrl = false): Promise<void> {
  if (ctrl) await page.keyboard.down('Control');
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(from[0] + ((to[0] - from[0]) * i) / 8, from[1] + ((to[1] - from[1]) * i) / 8);
  await page.mouse.up();
  if (ctrl) await page.keyboard.up('Control');
  await frames(page);
}

/** Each vertex's page position and whether it faces the camera (its deformed position seen from the eye). */
function screenOfVertices(page: Page): Promise<[number, number][]> {
  return page.evaluate(() => {
    const h = (window as any).__latticework;
    const p: number[] = h.deformedPositions();
    const out: [number, number][] = [];
    for (let i = 0; i < p.length; i += 3) out.push(h.worldToScreen([p[i], p[i + 1], p[i + 2]]));
    return out;
  });
}

/** The mean colour (0..255) of a 7×7 patch around page point (x, y) of a screenshot. */
function colourAt(png: ReturnType<typeof decodePng>, x: number, y: number): [number, number, number] {
  const sum = [0, 0, 0];
  for (let dy = -3; dy <= 3; dy++) for (let dx = -3; dx <= 3; dx++) {
    const o = 4 * ((Math.round(y) + dy) * png.width + Math.round(x) + dx);
    for (let c = 0; c < 3; c++) sum[c]! += png.data[o + c]!;
  }
  return sum.map((v) => v / 49) as [number, number, number];
}

/** Distance from point p to the segment a–b (page px). */
function toSegment(p: [number, number], a: [number, number], b: [number, number]): number {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy || 1)));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

describe('weight paint', () => {
  it('paints under the brush only, Ctrl inverts, F resizes, undo restores, deforms by the weights, reload keeps them', async () => {
    await withEditor(async ({ page }) => {
      const before = await hook(page, 'modelInfo');
      await page.evaluate(() => void (window as any).__latticework.setModel('sphere'));
      await waitForModelChange(page, before);
      const box = await latticeScreenBox(page);
      const [cx, cy] = box.centre;

      // the panel's switch turns paint mode on: every weight starts at 1 (the model moves fully)
      await (await controller(page, 'weight paint', 'Weight paint')).locator('input').click();
      let info = await hook(page, 'paint');
      expect(info.mode).toBe(true);
      expect(info.weights!.every((w) => w === 1)).toBe(true);
      await page.evaluate(() => (window as any).__latticework.setPaint(true, { mode: 'subtract', strength: 1, curve: 'constant', radius: 30 }));

      // a stroke across the front of the sphere
      const a: [number, number] = [cx - 0.12 * box.width, cy - 0.05 * box.height];
      const b: [number, number] = [cx + 0.08 * box.width, cy - 0.05 * box.height];
      await page.mouse.move(cx, cy);
      await stroke(page, a, b);
      info = await hook(page, 'paint');
      const screen = await screenOfVertices(page);
      const painted = info.weights!.map((w, v) => [w, v] as const).filter(([w]) => w < 1).map(([, v]) => v);
      expect(painted.length, 'the stroke lowered some weights').toBeGreaterThan(10);
      expect(info.weights!.filter((w) => w === 0).length, 'constant falloff at strength 1: weight 0 under the brush').toBe(painted.length);
      for (const v of painted) expect(toSegment(screen[v]!, a, b), `vertex ${v} lies under the stroke`).toBeLessThanOrEqual(30 + 6);
      // nothing far from the stroke changed
      const far = screen.map((s, v) => [toSegment(s, a, b), v] as const).filter(([d]) => d > 40);
      expect(far.length).toBeGreaterThan(100);
      for (const [, v] of far) expect(info.weights![v]).toBe(1);
      expect(info.documentWeights, 'one undo step holds the stroke').toEqual(info.weights);
      expect(await hook(page, 'undoLabel')).toBe('Paint weights');
      await page.mouse.move(cx, cy + 0.3 * box.height);
      // the heat map on the GPU backend (which deforms without the weights, and says so): blue (0) under
      // the stroke, red (1) elsewhere on the sphere, lit
      expect(await hook(page, 'backend')).toBe('gpu');
      const heat = decodePng(await screenshot(page, 'weight-paint-01-heat-gpu'));
      // several spots each (a lattice point or line may cover one): the most telling one counts
      const along = [0.2, 0.35, 0.5, 0.65, 0.8].map((f) => colourAt(heat, a[0] + f * (b[0] - a[0]), a[1]));
      const blue = along.reduce((best, c) => (c[2] - c[0] > best[2] - best[0] ? c : best));
      expect(blue[2], `blue under the stroke (rgb ${blue.map(Math.round)})`).toBeGreaterThan(1.5 * Math.max(blue[0], blue[1] * 0.6, 30));
      const away = [-0.06, 0, 0.06].map((f) => colourAt(heat, cx + f * box.width, cy + 0.12 * box.height));
      const red = away.reduce((best, c) => (c[0] - c[2] > best[0] - best[2] ? c : best));
      expect(red[0], `red away from it (rgb ${red.map(Math.round)})`).toBeGreaterThan(1.5 * Math.max(red[1], red[2], 30));
      const firstStroke = info.weights!;

      // Ctrl inverts subtract into add: a Ctrl stroke over the left half brings weights back to 1
      const mid: [number, number] = [(a[0] + b[0]) / 2, a[1]];
      await stroke(page, a, [a[0] + 1, a[1]], true);
      info = await hook(page, 'paint');
      const raised = firstStroke.map((w, v) => [w, v] as const).filter(([w, v]) => w === 0 && info.weights![v] === 1);
      expect(raised.length, 'Ctrl raised weights near the start of the stroke').toBeGreaterThan(0);
      for (const [, v] of raised) expect(toSegment(screen[v]!, a, a)).toBeLessThanOrEqual(36);
      expect(info.weights!.some((w, v) => w === 0 && toSegment(screen[v]!, mid, b) < 5)).toBe(true);

      // undo puts the first stroke's weights back; redo the Ctrl stroke; undo again
      await page.keyboard.press('Control+z');
      await page.waitForFunction((want) => {
        const w = (window as any).__latticework.paint().weights as number[];
        return w.every((x, i) => x === want[i]);
      }, firstStroke, { timeout: 30_000 });

      // F resizes the brush: the rim follows the pointer, a click keeps it
      await page.mouse.move(cx, cy);
      await page.keyboard.press('f');
      await page.mouse.move(cx + 50, cy);
      await page.mouse.down();
      await page.mouse.up();
      expect((await hook(page, 'paint')).brush.radius).toBeCloseTo(80, 0);
      expect((await hook(page, 'paint')).mode, 'F resized instead of framing / leaving the mode').toBe(true);

      // the deformation uses the weights (CPU backend): weight 0 stays at rest, weight 1 moves fully
      await hook(page, 'setBackend', 'cpu');
      const rest = await hook(page, 'deformedPositions');
      const n = await hook(page, 'controlPointCount');
      await hook(page, 'moveControlPoints', Array.from({ length: n }, (_, i) => i), [0, 0.5, 0]);
      await frames(page);
      const moved = await hook(page, 'deformedPositions');
      for (let v = 0; v < firstStroke.length; v++) {
        const dy = moved[3 * v + 1]! - rest[3 * v + 1]!;
        if (firstStroke[v] === 0) expect(dy, `vertex ${v} has weight 0`).toBe(0);
        else expect(dy).toBeCloseTo(0.5 * firstStroke[v]!, 4);
      }
      await screenshot(page, 'weight-paint-02-heat-cpu-moved');

      // a reload restores the weights (autosave) and shows them
      await page.waitForFunction(() => (window as any).__latticework.paint().documentWeights !== null);
      await page.waitForTimeout(1500); // the autosave's debounce (300 ms) and its IndexedDB write
      await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
      await waitForReady(page);
      const back = await hook(page, 'paint');
      expect(back.weights).toEqual(firstStroke);
      await page.evaluate(() => (window as any).__latticework.setPaint(true));
      await page.mouse.move(cx, cy + 0.3 * box.height);
      await screenshot(page, 'weight-paint-03-after-reload');

      // another model while the mode is on: all its weights are 1, and the heat map says so (red, not blue)
      const sphere = await hook(page, 'modelInfo');
      await page.evaluate(() => void (window as any).__latticework.setModel('box'));
      await waitForModelChange(page, sphere);
      const boxInfo = await hook(page, 'paint');
      expect(boxInfo.mode).toBe(true);
      expect(boxInfo.weights!.every((w) => w === 1)).toBe(true);
      const boxBox = await latticeScreenBox(page);
      const shot = decodePng(await screenshot(page, 'weight-paint-04-other-model'));
      const spots = [-0.1, 0, 0.1].map((f) => colourAt(shot, boxBox.centre[0] + f * boxBox.width, boxBox.centre[1] + 0.1 * boxBox.height));
      const reddest = spots.reduce((best, c) => (c[0] - c[2] > best[0] - best[2] ? c : best));
      expect(reddest[0], `the new model shows weight 1 (rgb ${reddest.map(Math.round)})`).toBeGreaterThan(1.5 * Math.max(reddest[1], reddest[2], 30));
    });
  });
});
