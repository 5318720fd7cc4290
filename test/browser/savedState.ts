import type { Page } from 'playwright-core';

/**
 * Waits until the editor's autosave (src/app/assets/persistence.ts: database 'latticework', store
 * 'latticework', key 'editor-state') holds a record for which `matches` is true. Returns false on timeout
 * instead of throwing, so the caller's reload-and-compare assertions report what actually went wrong.
 * Never creates the database itself: an empty database made here would lack the store and break saves.
 */
export async function waitForSavedState(page: Page, expected: { lattice?: string; modelName?: string }, timeout = 20_000): Promise<boolean> {
  // page.waitForFunction does not await an async predicate (a Promise is truthy), so poll with evaluate.
  const deadline = Date.now() + timeout;
  for (;;) {
    const record = await readSavedState(page);
    const matches = record !== undefined
      && (expected.lattice === undefined || record.lattice === expected.lattice)
      && (expected.modelName === undefined || record.modelName === expected.modelName);
    if (matches) return true;
    if (Date.now() > deadline) return false;
    await page.waitForTimeout(200); // poll interval of a condition wait, not a fixed sleep
  }
}

/** The stored record's lattice text and model name, or undefined when nothing is stored. */
export function readSavedState(page: Page): Promise<{ lattice: unknown; modelName: unknown; modelKind: unknown } | undefined> {
  return page.evaluate(async () => {
    const dbs = await indexedDB.databases();
    if (!dbs.some((d) => d.name === 'latticework')) return undefined;
    return new Promise<{ lattice: unknown; modelName: unknown; modelKind: unknown } | undefined>((resolve) => {
      const open = indexedDB.open('latticework');
      open.onerror = () => resolve(undefined);
      open.onsuccess = () => {
        const db = open.result;
        if (!db.objectStoreNames.contains('latticework')) { db.close(); resolve(undefined); return; }
        const get = db.transaction('latticework', 'readonly').objectStore('latticework').get('editor-state');
        get.onsuccess = () => {
          db.close();
          const r = get.result as { lattice?: unknown; model?: { name?: unknown; kind?: unknown } } | undefined;
          resolve(r ? { lattice: r.lattice, modelName: r.model?.name, modelKind: r.model?.kind } : undefined);
        };
        get.onerror = () => { db.close(); resolve(undefined); };
      };
    });
  });
}
