// An edit between keys with auto-key off is not keyed, and every way of editing says so (issue item 18):
// the "Not keyed" warning is on the message line after the edit, read a frame later as a person sees it,
// and still there on the next frame, however the edit was made (the modal G/R/S's "done" does not hide it).
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { screenshot, editorPerScenario } from './harness.js';
import { clickButton, hook, typeInto } from './editorDriver.js';
import { dragGizmoAxis } from './gizmoDrag.js';
import { latticeScreenBox } from './measure.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

type Probe = import('../../src/app/testHook.js').TimelineProbe;

function probe<K extends keyof Probe>(page: Page, method: K, ...args: Parameters<Probe[K]>): Promise<Awaited<ReturnType<Probe[K]>>> {
  return page.evaluate(async ([m, a]) => {
    const t = (window as unknown as { __latticework: { timeline: Record<string, (...x: unknown[]) => unknown> } }).__latticework.timeline;
    return await t[m](...a);
  }, [method, args] as [string, unknown[]]) as never;
}

async function frame(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => ok())));
}

/** What the message line shows (hidden: empty). */
async function message(page: Page): Promise<{ text: string; shown: boolean; warning: boolean }> {
  return page.evaluate(() => {
    const el = document.querySelector<HTMLElement>('#message')!;
    return { text: el.textContent ?? '', shown: !el.hidden && getComputedStyle(el).display !== 'none', warning: el.classList.contains('warning') };
  });
}

async function scrub(page: Page, time: number): Promise<void> {
  const [x, y] = await probe(page, 'trackPoint', time);
  await page.mouse.click(x, y + 14); // below the diamonds: a scrub, not a press on a key
}

async function select(page: Page, index: number): Promise<void> {
  const [x, y] = await hook(page, 'controlPointToScreen', index);
  await page.mouse.click(x, y);
  expect(await hook(page, 'selection')).toEqual([index]);
}

async function drag(page: Page, from: [number, number], to: [number, number]): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  for (let s = 1; s <= 6; s++) await page.mouse.move(from[0] + ((to[0] - from[0]) * s) / 6, from[1] + ((to[1] - from[1]) * s) / 6);
  await page.mouse.up();
}

const maxDiff = (a: number[], b: number[]) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i]!)), a.length === b.length ? 0 : Infinity);

describe('edits between keys', () => {
  it('every way of editing the points shows "Not keyed", after the edit and on the next frame', async () => {
    await withEditor(async ({ page }) => {
      await page.keyboard.press('k');
      await scrub(page, 1);
      await page.keyboard.press('k');
      expect(await probe(page, 'keyTimes')).toEqual([0, 1]);
      const box = await latticeScreenBox(page);
      const empty: [number, number] = [box.x + box.width + 40, box.y + 20];

      const edits: [string, () => Promise<void>][] = [
        ['pointer drag', async () => {
          const [x, y] = await hook(page, 'controlPointToScreen', 63);
          await drag(page, [x, y], [x + 40, y - 30]);
        }],
        ['gizmo drag', async () => {
          await select(page, 63);
          expect(await dragGizmoAxis(page, 63, 50), 'the gizmo moved the point').toBeDefined();
        }],
        ['G Y 0.3 Enter', async () => {
          await select(page, 63);
          await page.mouse.move(...empty);
          for (const k of ['g', 'y', '0', '.', '3', 'Enter']) await page.keyboard.press(k);
        }],
        ['R 30 Enter', async () => {
          await page.mouse.move(...empty);
          await page.keyboard.press('a'); // all: rotating one point about itself moves nothing
          for (const k of ['r', '3', '0', 'Enter']) await page.keyboard.press(k);
        }],
        ['S 2 Enter', async () => {
          await page.mouse.move(...empty);
          await page.keyboard.press('a');
          for (const k of ['s', '2', 'Enter']) await page.keyboard.press(k);
        }],
        ['typed centre x', async () => {
          await select(page, 63);
          const x = (await hook(page, 'controlPoint', 63))[0];
          await typeInto(page, 'centre x', (x + 0.25).toFixed(3));
        }],
        ['surface drag', async () => {
          await page.mouse.move(...empty);
          await page.keyboard.press('d');
          const [cx, cy] = box.centre;
          await page.mouse.move(cx, cy - 0.1 * box.height);
          await frame(page);
          expect((await hook(page, 'surface')).hover, 'the teapot under the cursor').not.toBeNull();
          await drag(page, [cx, cy - 0.1 * box.height], [cx + 30, cy - 0.1 * box.height - 40]);
        }],
        ['Reset', async () => {
          await page.mouse.move(...empty);
          await page.keyboard.press('d'); // the surface tool off again
          await hook(page, 'moveControlPoints', [21], [0.2, 0.1, 0]); // something for Reset to undo
          await scrub(page, 0.5);
          await page.evaluate(() => { document.querySelector('#message')!.textContent = ''; });
          await clickButton(page, 'Reset', 'Lattice');
          await page.waitForFunction(() => (window as any).__latticework.undoLabel() === 'Reset lattice', undefined, { polling: 50 });
        }],
      ];
      for (const [name, edit] of edits) {
        await scrub(page, 0.5);
        expect(await probe(page, 'time'), name).toBeCloseTo(0.5, 9);
        const pose = await probe(page, 'poseAt', 0.5);
        await page.evaluate(() => { document.querySelector('#message')!.textContent = ''; });
        await edit();
        if (name !== 'Reset') expect(maxDiff(await probe(page, 'latticePoints'), pose), `${name} moved points`).toBeGreaterThan(1e-3);
        expect(await probe(page, 'keyTimes'), `${name} set no key`).toEqual([0, 1]);
        await frame(page);
        const after = await message(page);
        expect(after.text, `${name}: the message a frame after the edit`).toMatch(/^Not keyed/);
        expect(after.shown && after.warning, name).toBe(true);
        await frame(page);
        expect((await message(page)).text, `${name}: still on the next frame`).toMatch(/^Not keyed/);
        if (name === 'G Y 0.3 Enter') await screenshot(page, 'unkeyed-01-modal-grab');
      }
      await screenshot(page, 'unkeyed-02-reset');
    });
  });
});
