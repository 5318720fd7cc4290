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

/** Runs `work` on the editor's object store in the page (the database exists once the editor has started). */
function withStore<T>(page: Page, mode: IDBTransactionMode, work: string, arg: unknown): Promise<T> {
  return page.evaluate(([m, body, a]) => new Promise((resolve, reject) => {
    const open = indexedDB.open('latticework');
    open.onerror = () => reject(open.error);
    open.onsuccess = () => {
      const db = open.result;
      const tx = db.transaction('latticework', m as IDBTransactionMode);
      // eslint-disable-next-line @typescript-eslint/no-implied-eval
      const request = new Function('store', 'arg', body)(tx.objectStore('latticework'), a) as IDBRequest;
      request.onsuccess = () => { db.close(); resolve(request.result); };
      request.onerror = () => { db.close(); reject(request.error); };
    };
  }), [mode, work, arg] as const) as Promise<T>;
}

/** Writes `value` under `key` in the editor's store, as a corrupt or old save would have left it. */
export function writeStoredRecord(page: Page, key: string, value: unknown): Promise<unknown> {
  return withStore(page, 'readwrite', 'return store.put(arg.value, arg.key);', { key, value });
}

/** The stored record under `key` (structured-cloned out of the page: ArrayBuffers come back as {}). */
export function readStoredRecord(page: Page, key: string): Promise<any> {
  return withStore(page, 'readonly', 'return store.get(arg);', key);
}

/** Every key in the editor's store. */
export function storedKeys(page: Page): Promise<string[]> {
  return withStore(page, 'readonly', 'return store.getAllKeys();', null);
}
