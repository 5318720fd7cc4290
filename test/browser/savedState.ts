import type { Page } from 'playwright-core';

/**
 * Waits until the editor's autosave (src/app/assets/persistence.ts: database 'latticework', store
 * 'latticework', key 'editor-state') holds a record for which `matches` is true. Returns false on timeout
 * instead of throwing, so the caller's reload-and-compare assertions report what actually went wrong.
 * Never creates the database itself: an empty database made here would lack the store and break saves.
 */
export async function waitForSavedState(page: Page, expected: { lattice?: string; modelName?: string }, timeout = 20_000): Promise<boolean> {
  try {
    await page.waitForFunction(async (want) => {
      const dbs = await indexedDB.databases();
      if (!dbs.some((d) => d.name === 'latticework')) return false;
      const record = await new Promise<Record<string, unknown> | undefined>((resolve) => {
        const open = indexedDB.open('latticework');
        open.onerror = () => resolve(undefined);
        open.onsuccess = () => {
          const db = open.result;
          if (!db.objectStoreNames.contains('latticework')) { db.close(); resolve(undefined); return; }
          const get = db.transaction('latticework', 'readonly').objectStore('latticework').get('editor-state');
          get.onsuccess = () => { db.close(); resolve(get.result as Record<string, unknown> | undefined); };
          get.onerror = () => { db.close(); resolve(undefined); };
        };
      });
      if (!record) return false;
      if (want.lattice !== undefined && record.lattice !== want.lattice) return false;
      if (want.modelName !== undefined && (record.model as { name?: string } | undefined)?.name !== want.modelName) return false;
      return true;
    }, expected, { timeout, polling: 250 });
    return true;
  } catch {
    return false;
  }
}
