// What a careless user still broke on screen (issue "What a careless or hostile user still breaks", items
// 16, 19 and 20): typing one centre field moved the others, the `?` overlay did not fit the window, the
// modal header covered the point being dragged, the panel's last row sat under the "more below" cue, the
// progress bar at 0 % was drawn full, and the status bar said "open mesh · lattice vol ×1.000" for the
// teapot. One page, driven with the mouse and keys; each scenario leaves the size at 1280×800.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, beforeEach, describe, expect, it, vi } from 'vitest';
import { screenshot, startEditorHarness, VIEWPORT, type EditorHarness, type EditorPage } from './harness.js';
import { controller, hook, typeInto, waitForMessage } from './editorDriver.js';

vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

let harness: EditorHarness;
let editor: EditorPage;
let page: Page;
beforeAll(async () => {
  harness = await startEditorHarness();
  editor = await harness.open();
  page = editor.page;
});
// a failed scenario must not leave the overlay open or a transform running for the next
beforeEach(async () => {
  if (await page.locator('#help').isVisible()) await page.keyboard.press('Escape');
  if (await page.locator('#modal-header').isVisible()) await page.keyboard.press('Escape');
});
afterAll(async () => {
  await editor?.close();
  await harness?.close();
});

type Rect = { left: number; top: number; right: number; bottom: number; width: number; height: number };
const rectOf = (selector: string): Promise<Rect> => page.locator(selector).first().evaluate((el) => {
  const r = el.getBoundingClientRect();
  return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
});
const until = (fn: string, arg?: unknown) => page.waitForFunction(fn, arg, { polling: 50, timeout: 60_000 });
const covers = (r: Rect, [x, y]: [number, number], margin: number) =>
  x >= r.left - margin && x <= r.right + margin && y >= r.top - margin && y <= r.bottom + margin;

async function selectPoint(i: number): Promise<[number, number]> {
  const p = await hook(page, 'controlPointToScreen', i);
  await page.mouse.click(p[0], p[1]);
  await until(`window.__latticework.selection().join() === '${i}'`);
  return p;
}

async function selectNone(): Promise<void> {
  await page.keyboard.press('Alt+KeyA');
  await until(`window.__latticework.selection().length === 0`);
}

describe('the panel writes what was typed, and only that', () => {
  it('typing centre x = 1.384 moves the point along x only: y and z keep their stored values, not the shown ones', async () => {
    const before = await hook(page, 'controlPoint', 21);
    await selectPoint(21);
    // the fields show 3 decimals; the stored y and z have more (the default lattice's points are not round)
    const shown = await (await controller(page, 'centre y')).locator('input').first().inputValue();
    expect(Number(shown), 'the test needs a y that the field rounds').not.toBe(before[1]);
    await typeInto(page, 'centre x', '1.384');
    await until(`window.__latticework.controlPoint(21)[0] !== ${before[0]}`);
    const after = await hook(page, 'controlPoint', 21);
    expect(after[0]).toBeCloseTo(1.384, 12);
    expect(after[1], 'y untouched').toBe(before[1]);
    expect(after[2], 'z untouched').toBe(before[2]);
    // and typing y then: x stays what it is now, z still untouched
    await typeInto(page, 'centre y', '0.5');
    await until(`window.__latticework.controlPoint(21)[1] !== ${before[1]}`);
    const again = await hook(page, 'controlPoint', 21);
    expect(again[0]).toBe(after[0]);
    expect(again[1]).toBeCloseTo(0.5, 12);
    expect(again[2]).toBe(before[2]);
    await screenshot(page, 'chrome-centre-typed');
    await page.keyboard.press('Control+KeyZ');
    await page.keyboard.press('Control+KeyZ');
    await until(`window.__latticework.controlPoint(21)[0] === ${before[0]}`);
    await selectNone();
  });
});

describe('the ? overlay fits the window', () => {
  // the two sizes, and a small window where the list has to scroll
  for (const size of [{ width: 1280, height: 800 }, { width: 1024, height: 640 }, { width: 860, height: 480 }]) {
    it(`at ${size.width}×${size.height} its box is inside the viewport and the wheel brings its last entry into view`, async () => {
      await page.setViewportSize(size);
      await page.keyboard.press('?');
      await until(`!!document.getElementById('help')?.getBoundingClientRect().height`);
      const box = await rectOf('#help');
      expect(box.top, 'top inside the window').toBeGreaterThanOrEqual(0);
      expect(box.left).toBeGreaterThanOrEqual(0);
      expect(box.bottom, 'bottom inside the window').toBeLessThanOrEqual(size.height);
      expect(box.right).toBeLessThanOrEqual(size.width);
      await screenshot(page, `chrome-help-${size.width}x${size.height}`);
      // a person scrolls with the wheel over it
      await page.mouse.move(box.left + box.width / 2, box.top + box.height / 2);
      for (let i = 0; i < 12; i++) await page.mouse.wheel(0, 300);
      await page.waitForTimeout(400);
      const last = await rectOf('#help .help-entry:last-child');
      const area = await rectOf('#help');
      expect(last.top, 'last entry below the overlay top').toBeGreaterThanOrEqual(area.top - 0.5);
      expect(last.bottom, 'last entry above the overlay bottom').toBeLessThanOrEqual(Math.min(area.bottom, size.height) + 0.5);
      expect(await page.locator('#help .help-entry:last-child').textContent()).toMatch(/this help/);
      await screenshot(page, `chrome-help-${size.width}x${size.height}-scrolled`);
      await page.keyboard.press('?');
      await until(`!document.getElementById('help')?.getBoundingClientRect().height`);
    });
  }
  it('(back to the test size)', async () => { await page.setViewportSize(VIEWPORT); });
});

describe('the modal header stays off the selection', () => {
  it('is one line, and a point grabbed up into the top band is not under it (nor one dragged low)', async () => {
    const [x, y] = await selectPoint(21);
    await page.keyboard.press('KeyG');
    const canvas = await rectOf('#viewport');
    // up to where the header used to be (top: 48 px in the canvas, two lines)
    const targets: [number, number][] = [[x, canvas.top + 60], [x, canvas.top + 25], [x, canvas.bottom - 30]];
    for (const [n, target] of targets.entries()) {
      await page.mouse.move(target[0], target[1], { steps: 6 });
      await until(`(() => { const h = document.getElementById('modal-header'); return h && !h.hidden; })()`);
      // the grab applies the last move on the next frame: give it a few frames before measuring
      let point = await hook(page, 'controlPointToScreen', 21);
      for (let f = 0; f < 40 && Math.hypot(point[0] - target[0], point[1] - target[1]) >= 3; f++) {
        await page.waitForTimeout(50);
        point = await hook(page, 'controlPointToScreen', 21);
      }
      expect(Math.hypot(point[0] - target[0], point[1] - target[1]), 'the point follows the mouse').toBeLessThan(3);
      const header = await rectOf('#modal-header');
      const lineHeight = await page.locator('#modal-header').evaluate((el) => parseFloat(getComputedStyle(el).lineHeight));
      expect(header.height, 'one line (and its padding)').toBeLessThan(2 * lineHeight);
      expect(header.right - header.left).toBeLessThanOrEqual(canvas.width);
      expect(covers(header, point, 6), `header ${JSON.stringify(header)} covers the point at ${point}`).toBe(false);
      await screenshot(page, `chrome-modal-header-${n}`);
    }
    await page.keyboard.press('Escape');
    await selectNone();
  });
});

describe('the panel column', () => {
  it('no row is drawn under the "more below" cue: the scrolling area ends where the cue begins', async () => {
    for (const size of [{ width: 1280, height: 800 }, { width: 1024, height: 640 }]) {
      await page.setViewportSize(size);
      await until(`!document.getElementById('scroll-cue').hidden`);
      const cue = await rectOf('#scroll-cue');
      const scroll = await rectOf('#panel-scroll');
      expect(scroll.bottom, 'the scroll area stops above the cue').toBeLessThanOrEqual(cue.top + 0.5);
      await screenshot(page, `chrome-panel-cue-${size.width}x${size.height}`);
    }
    await page.setViewportSize(VIEWPORT);
  });

  it('scrolled to the bottom (every folder open), its last row is fully visible, not under the "more below" cue', async () => {
    for (const size of [{ width: 1024, height: 640 }, { width: 1280, height: 800 }]) {
      await page.setViewportSize(size);
      await page.evaluate(() => {
        for (const t of document.querySelectorAll<HTMLElement>('#panel .lil-gui.lil-closed > .lil-title')) t.click();
      });
      const scroll = await rectOf('#panel-scroll');
      // over the labels (a wheel over a slider changes its value instead of scrolling)
      await page.mouse.move(scroll.left + 30, scroll.top + scroll.height / 2);
      // until it is at the bottom (folders animate open meanwhile, so the bottom moves for a while)
      for (let i = 0; i < 40; i++) {
        await page.mouse.wheel(0, 400);
        await page.waitForTimeout(150);
        if (await page.locator('#panel-scroll').evaluate((el) => el.scrollTop + el.clientHeight >= el.scrollHeight - 1)) break;
      }
      await page.waitForTimeout(300);
      const last = await rectOf('#panel .lil-controller:last-of-type');
      const rows = await page.locator('#panel .lil-controller').evaluateAll((els) => els.map((e) => e.getBoundingClientRect().bottom));
      const lastBottom = Math.max(...rows);
      const area = await rectOf('#panel-scroll');
      expect(lastBottom, 'the last row is inside the column').toBeLessThanOrEqual(area.bottom + 0.5);
      if (await page.locator('#scroll-cue').isVisible()) {
        const cue = await rectOf('#scroll-cue');
        expect(lastBottom, `the last row (bottom ${lastBottom}) is above the cue (top ${cue.top})`).toBeLessThanOrEqual(cue.top + 0.5);
      }
      expect(last.height).toBeGreaterThan(0);
      await screenshot(page, `chrome-panel-bottom-${size.width}x${size.height}`);
      await page.locator('#panel-scroll').evaluate((el) => { el.scrollTop = 0; });
    }
  });
});

describe('the status bar', () => {
  it('says nothing about volume for the open teapot (no jargon), and the volume for a closed sphere', async () => {
    const stats = page.locator('#stats');
    await until(`/control points/.test(document.getElementById('stats').textContent)`);
    await page.waitForTimeout(500); // the volume readout comes ~200 ms after a change
    const teapot = (await stats.textContent()) ?? '';
    expect(teapot).not.toMatch(/open mesh|lattice vol/);
    await hook(page, 'setModel', 'sphere');
    await until(`/volume [\\d.]+ \\(/.test(document.getElementById('stats').textContent)`);
    expect(await stats.textContent()).toMatch(/ · volume [\d.]+ \([+−]\d+\.\d\d%\)/);
    await screenshot(page, 'chrome-status-sphere');
  });
});

describe('an import that cannot be read', () => {
  it('a PLY declaring 2^31 vertices over a 36-byte body says so in src/io\'s words (as ffd does), not "Offset is outside the bounds"', async () => {
    const header = 'ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\nproperty float z\nend_header\n';
    const before = await hook(page, 'modelInfo');
    await page.setInputFiles('#file-input', { name: 'huge.ply', mimeType: 'application/octet-stream', buffer: Buffer.concat([Buffer.from(header, 'latin1'), Buffer.alloc(36)]) });
    const message = await waitForMessage(page, /huge\.ply/);
    expect(message.isError).toBe(true);
    expect(message.text).toMatch(/element vertex declares 2147483648 records, which need at least \d+ bytes, but the body holds 36/);
    expect(message.text).not.toMatch(/DataView|Offset/);
    expect(await hook(page, 'modelInfo')).toEqual(before);
    await screenshot(page, 'chrome-import-huge-ply');
  });
});

describe('the progress bar', () => {
  it('at 0 % its fill is empty, and it grows with the work', async () => {
    type Reading = { percent: number; now: number; fill: number; track: number } | null;
    // plain page script (no transpiled helpers): the box's percent, the bar's value and its fill and track widths
    const READ = `(() => {
      const el = document.getElementById('subdivision-progress');
      const track = el && el.querySelector('[role="progressbar"]');
      const fill = track && track.firstElementChild;
      if (!el || !track || !fill) return null;
      return { percent: Number(el.dataset.percent), now: Number(track.getAttribute('aria-valuenow')),
        fill: fill.getBoundingClientRect().width, track: track.clientWidth };
    })()`;
    // the box as it first appears (before any worker message can arrive: observers run before the next task)
    await page.evaluate(`(() => {
      const observer = new MutationObserver(() => {
        if (!document.getElementById('subdivision-progress')) return;
        window.__firstProgress = ${READ} ?? 'no measurable bar';
        observer.disconnect();
      });
      observer.observe(document.body, { childList: true, subtree: true });
    })()`);
    await typeInto(page, 'subdivision', '3');
    const box = page.locator('#subdivision-progress');
    await until(`window.__firstProgress !== undefined`);
    const first = await page.evaluate(`window.__firstProgress`) as Reading | string;
    await screenshot(page, 'chrome-progress-start');
    expect(first).toMatchObject({ percent: 0, now: 0, fill: 0 });
    expect((first as { track: number }).track).toBeGreaterThan(50);
    // every reading while it runs: the fill is the fraction of the track
    let readings = 0;
    while (await box.count()) {
      const now = await page.evaluate(READ) as Reading;
      if (now) { expect(now.fill).toBeCloseTo(now.track * now.now, 0); readings++; }
      await page.waitForTimeout(30);
    }
    expect(readings).toBeGreaterThan(0);
  });
});
