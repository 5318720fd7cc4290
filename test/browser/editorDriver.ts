import { readFile } from 'node:fs/promises';
import type { Download, Locator, Page } from 'playwright-core';
import { STEP_TIMEOUT } from './harness.js';
import type { LatticeworkHook } from '../../src/app/testHook.js';

/** The editor's test hook, window.__latticework: the app's own declaration is the contract. */
export type { LatticeworkHook };

type HookMethod = { [K in keyof LatticeworkHook]: LatticeworkHook[K] extends (...a: never[]) => unknown ? K : never }[keyof LatticeworkHook];

/** Calls one hook method in the page and returns its (awaited, JSON-serialisable) result. */
export function hook<K extends HookMethod>(page: Page, method: K, ...args: Parameters<LatticeworkHook[K]>):
  Promise<Awaited<ReturnType<LatticeworkHook[K]>>> {
  return page.evaluate(async ([m, a]) => {
    const api = (window as unknown as { __latticework: Record<string, (...x: unknown[]) => unknown> }).__latticework;
    if (typeof api?.[m] !== 'function') throw new Error(`window.__latticework.${m} is not a function`);
    return await api[m](...a);
  }, [method, args] as [string, unknown[]]) as never;
}

/** A snapshot of everything the tests compare across actions. */
export async function snapshot(page: Page): Promise<{ lattice: string; positions: number[]; info: { name: string; vertices: number; meshes: number } }> {
  return {
    lattice: await hook(page, 'latticeJson'),
    positions: await hook(page, 'deformedPositions'),
    info: await hook(page, 'modelInfo'),
  };
}

/**
 * The lil-gui controller whose label is exactly `label` (optionally inside the folder titled `folder`),
 * with every enclosing folder opened so it can be clicked or typed into.
 */
export async function controller(page: Page, label: string, folder?: string): Promise<Locator> {
  const found = await page.evaluate(([wanted, folderTitle]) => {
    // lil-gui 0.21 prefixes its classes ('lil-controller'); older releases did not ('controller').
    const title = ':scope > .lil-title, :scope > .title';
    const folders = [...document.querySelectorAll<HTMLElement>('.lil-gui')];
    const scope = folderTitle
      ? folders.filter((f) => f.querySelector(title)?.textContent?.trim() === folderTitle)
      : [document.body];
    const matches = scope.flatMap((s) => [...s.querySelectorAll<HTMLElement>('.lil-controller, .controller')])
      .filter((c) => c.querySelector('.lil-name, .name')?.textContent?.trim() === wanted);
    const unique = [...new Set(matches)];
    if (unique.length === 0) return { error: `no lil-gui controller labelled '${wanted}'${folderTitle ? ` in folder '${folderTitle}'` : ''}` };
    if (unique.length > 1) return { error: `${unique.length} lil-gui controllers labelled '${wanted}'; name a folder` };
    for (let el: HTMLElement | null = unique[0]; el; el = el.parentElement) {
      const closed = el.classList.contains('lil-closed') || el.classList.contains('closed');
      if (el.classList.contains('lil-gui') && closed) el.querySelector<HTMLElement>(title)?.click();
    }
    const marker = `lw-test-${Math.random().toString(36).slice(2)}`;
    unique[0].setAttribute('data-test-target', marker);
    return { marker };
  }, [label, folder] as const);
  if ('error' in found) throw new Error(found.error);
  const locator = page.locator(`[data-test-target="${found.marker}"]`);
  await locator.scrollIntoViewIfNeeded();
  return locator;
}

/** Clicks a toolbar button or a lil-gui button (function controller) by its label. */
export async function clickButton(page: Page, label: string, folder?: string): Promise<void> {
  // the frequent actions (Undo, Export OBJ, Save lattice, ...) live on the toolbar, not in the panel
  const onToolbar = page.locator('#toolbar').getByRole('button', { name: label, exact: true });
  if (!folder && await onToolbar.count() === 1) {
    await onToolbar.click();
    return;
  }
  await (await controller(page, label, folder)).locator('button, .lil-widget, .widget').first().click();
}

/** Types into a lil-gui number/text field and commits it with Enter (lil-gui fires onFinishChange on blur). */
export async function typeInto(page: Page, label: string, value: string, folder?: string): Promise<void> {
  const input = (await controller(page, label, folder)).locator('input').first();
  await input.fill(value);
  await input.press('Enter');
}

/** Clicks an export/save button and returns the downloaded file's name and bytes. */
export async function download(page: Page, buttonLabel: string, folder?: string): Promise<{ name: string; bytes: Buffer }> {
  const [file]: [Download, void] = await Promise.all([
    page.waitForEvent('download', { timeout: STEP_TIMEOUT * 2 }),
    clickButton(page, buttonLabel, folder),
  ]);
  const path = await file.path();
  return { name: file.suggestedFilename(), bytes: await readFile(path) };
}

/** Waits until modelInfo() differs from `before` (an import/setModel finished) and the editor is ready. */
export async function waitForModelChange(page: Page, before: { name: string; vertices: number; meshes: number }): Promise<void> {
  await page.waitForFunction((old) => {
    const api = (window as unknown as { __latticework?: LatticeworkHook }).__latticework;
    if (!api?.ready) return false;
    const info = api.modelInfo();
    return info.name !== old.name || info.vertices !== old.vertices || info.meshes !== old.meshes;
  }, before, { timeout: STEP_TIMEOUT * 2, polling: 100 });
}

/** The #message text once it matches `pattern` (and whether it carries the error class). */
export async function waitForMessage(page: Page, pattern: RegExp): Promise<{ text: string; isError: boolean }> {
  const message = page.locator('#message');
  await page.waitForFunction(([source, flags]) => new RegExp(source, flags).test(document.querySelector('#message')?.textContent ?? ''),
    [pattern.source, pattern.flags] as const, { timeout: STEP_TIMEOUT * 2, polling: 100 });
  return { text: (await message.textContent()) ?? '', isError: await message.evaluate((el) => el.classList.contains('error')) };
}

export function bytesOf(buffer: Buffer): ArrayBuffer {
  return buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength) as ArrayBuffer;
}
