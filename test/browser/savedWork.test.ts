// The editor keeps the user's work and says so on the page when it cannot: a failing autosave raises a
// notice with a download of the session until a save works again; a saved session that cannot be
// restored is kept aside (never overwritten), and a notice that stays until dismissed offers it.
import { readFile } from 'node:fs/promises';
import { describe, expect, it, vi } from 'vitest';
import type { Download, Page } from 'playwright-core';
import { editorPerScenario, READY_TIMEOUT, screenshot, STEP_TIMEOUT, waitForReady } from './harness.js';
import { hook, waitForMessage } from './editorDriver.js';
import { readSavedState, readStoredRecord, storedKeys, waitForSavedState, writeStoredRecord } from './savedState.js';
import { decodeSessionFile } from '../../src/app/autosave/sessionFile.js';
import { decodePng, pixelStats } from './png.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });
const scenario = editorPerScenario();

const ASIDE = 'editor-state-unrestored-';

/** Clicks `button` of the notice `notice` and returns the download's name and text. */
async function downloadFrom(page: Page, notice: string, button: string): Promise<{ name: string; text: string }> {
  const [file]: [Download, void] = await Promise.all([
    page.waitForEvent('download', { timeout: STEP_TIMEOUT * 2 }),
    page.locator(notice).getByRole('button', { name: button, exact: true }).click(),
  ]);
  return { name: file.suggestedFilename(), text: await readFile(await file.path(), 'utf8') };
}

/** Drops a file named `name` holding `text` on the page, as a drag from the desktop would. */
function drop(page: Page, text: string, name: string): Promise<void> {
  return page.evaluate(([t, n]) => {
    const data = new DataTransfer();
    data.items.add(new File([t], n, { type: 'application/json' }));
    window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, [text, name] as const);
}

async function reload(page: Page): Promise<void> {
  await page.reload({ waitUntil: 'load', timeout: READY_TIMEOUT });
  await waitForReady(page);
}

/** An edit (one undo step: the autosave saves after it); returns the lattice it leaves. */
async function edit(page: Page, dx: number): Promise<string> {
  await hook(page, 'moveControlPoints', [21], [dx, 0.1, 0]);
  return hook(page, 'latticeJson');
}

/** The notice is on screen, in the canvas area, clear of the panel and the toolbar. */
async function expectShownInCanvas(page: Page, selector: string): Promise<void> {
  const notice = page.locator(selector);
  await expect.poll(() => notice.isVisible(), { timeout: STEP_TIMEOUT }).toBe(true);
  const box = (await notice.boundingBox())!;
  const canvas = (await page.locator('#viewport').boundingBox())!;
  const side = (await page.locator('#side').boundingBox())!;
  expect(box.y).toBeGreaterThanOrEqual(canvas.y);
  expect(box.x).toBeGreaterThanOrEqual(canvas.x);
  expect(box.x + box.width).toBeLessThan(side.x);
  expect(await notice.getAttribute('role')).toBe('alert');
}

describe('saved work', () => {
  it('a save the browser refuses (storage full) shows a notice with a working download until a save works again', () => scenario(async ({ page }) => {
    const first = await edit(page, 0.2);
    expect(await waitForSavedState(page, { lattice: first })).toBe(true);
    await page.evaluate(() => {
      const w = window as unknown as { realPut?: typeof IDBObjectStore.prototype.put };
      w.realPut = IDBObjectStore.prototype.put;
      IDBObjectStore.prototype.put = function () { throw new DOMException('The quota has been exceeded.', 'QuotaExceededError'); };
    });
    const unsaved = await edit(page, 0.3);
    const notice = '[data-notice="autosave-failed"]';
    await expectShownInCanvas(page, notice);
    expect(await page.locator(notice).textContent()).toMatch(
      /^Autosave failed: the browser's storage is full \(QuotaExceededError\)\. Your changes since \d{1,2}:\d\d:\d\d( [AP]M)? are not saved in this browser\.Download session file$/);
    expect(await page.locator(notice).getByRole('button', { name: 'Dismiss' }).count(), 'it stays while it is true').toBe(0);
    expect(pixelStats(decodePng(await screenshot(page, 'saved-work-autosave-failed'))).fraction).toBeGreaterThan(0.03);
    expect((await readSavedState(page))?.lattice, 'the store still holds the last good save').toBe(first);
    // a status message goes above the notice, never over it
    await page.mouse.move(300, 400);
    await page.keyboard.press('KeyF'); // nothing selected: frames the lattice, with a status message
    await waitForMessage(page, /Framed the lattice/);
    const message = (await page.locator('#message').boundingBox())!;
    expect((await page.locator(notice).boundingBox())!.y).toBeGreaterThanOrEqual(message.y + message.height);
    await screenshot(page, 'saved-work-notice-under-message');

    const file = await downloadFrom(page, notice, 'Download session file');
    expect(file.name).toBe('teapot-session.latticework.json');
    const session = decodeSessionFile(file.text);
    expect(session.lattice).toBe(unsaved);
    expect(session.model).toEqual({ kind: 'builtin', name: 'teapot' });

    // another failing save keeps the notice; once the browser takes saves again it goes
    await edit(page, 0.1);
    await page.evaluate(() => {
      const w = window as unknown as { realPut: typeof IDBObjectStore.prototype.put };
      IDBObjectStore.prototype.put = w.realPut;
    });
    const later = await edit(page, -0.2);
    expect(await waitForSavedState(page, { lattice: later })).toBe(true);
    await expect.poll(() => page.locator(notice).count(), { timeout: STEP_TIMEOUT }).toBe(0);
    await waitForMessage(page, /^Autosave works again$/);

    // a junk session file is refused with the reason (the lattice loader never sees it); the document stays
    await drop(page, 'not json', 'junk-session.latticework.json');
    expect((await waitForMessage(page, /^junk-session\.latticework\.json: not a session file: /)).isError).toBe(true);
    expect(await hook(page, 'latticeJson')).toBe(later);
    // the downloaded file opens again: dropped on the page it asks (there is work), then restores it
    await drop(page, file.text, file.name);
    const dialog = page.locator('dialog.confirm');
    await expect.poll(() => dialog.isVisible(), { timeout: STEP_TIMEOUT }).toBe(true);
    const loaded = page.waitForEvent('load', { timeout: READY_TIMEOUT });
    await dialog.getByRole('button', { name: 'Open', exact: true }).click();
    await loaded;
    await waitForReady(page);
    expect(await hook(page, 'latticeJson')).toBe(unsaved);
  }));

  const records: [string, (valid: Record<string, unknown>) => unknown, RegExp][] = [
    ['a junk record', () => 'garbage', /not an object/],
    ['a record of a newer version', (valid) => ({ ...valid, version: 2 }), /unknown version 2/],
    ['a record whose file is missing', (valid) => ({ ...valid, model: { kind: 'file', name: 'gone.stl', file: 'file:nope' } }), /the saved file 'gone\.stl' is missing from the database/],
    ['a record whose lattice does not load', (valid) => ({ ...valid, lattice: '{"format":"latticework/lattice","counts":"x"}' }), /./],
  ];

  it.each(records)('%s: a notice after the reload (painted, until dismissed), the record kept aside, and its download', (label, make, reason) => scenario(async ({ page }) => {
    const lattice = await edit(page, 0.2);
    expect(await waitForSavedState(page, { lattice })).toBe(true);
    const bad = make(await readStoredRecord(page, 'editor-state'));
    await writeStoredRecord(page, 'editor-state', bad);
    await reload(page);

    const notice = `[data-notice^="unrestored-${ASIDE}"]`;
    await expectShownInCanvas(page, notice);
    const text = await page.locator(notice).locator('.notice-text').textContent();
    expect(text).toMatch(/^The saved session could not be restored \(.+\)\. It is kept aside;$/);
    expect(text).toMatch(reason);
    const name = label.replace(/\W+/g, '-');
    expect(pixelStats(decodePng(await screenshot(page, `saved-work-unrestored-${name}`))).fraction).toBeGreaterThan(0.03);
    // the default scene started (the loader's own messages do not take the notice away)
    expect((await hook(page, 'modelInfo')).name).toBe('teapot');

    const asideKey = (await storedKeys(page)).find((k) => k.startsWith(ASIDE))!;
    expect(asideKey).toBeDefined();
    // the next autosave writes the new session, never over the kept one
    const after = await edit(page, -0.3);
    expect(await waitForSavedState(page, { lattice: after })).toBe(true);
    const kept = await readStoredRecord(page, asideKey);
    expect(kept.record).toEqual(typeof bad === 'string' ? bad : JSON.parse(JSON.stringify(bad)));
    expect(await page.locator(notice).isVisible(), 'it stays until dismissed').toBe(true);

    const file = await downloadFrom(page, notice, 'Download it');
    expect(file.name).toMatch(/-session\.latticework\.json$/);
    const parsed = JSON.parse(file.text);
    expect(parsed).toMatchObject({ format: 'latticework/session', version: 1 });
    expect(parsed.state).toEqual(typeof bad === 'string' ? bad : JSON.parse(JSON.stringify(bad)));

    await page.locator(notice).getByRole('button', { name: 'Dismiss', exact: true }).click();
    expect(await page.locator(notice).count()).toBe(0);
    // dismissed, the record stays aside; a reload restores the new session without a notice
    await reload(page);
    expect(await hook(page, 'latticeJson')).toBe(after);
    expect(await page.locator('#notices .notice').count()).toBe(0);
    expect(await readStoredRecord(page, asideKey)).toBeDefined();
  }));
});
