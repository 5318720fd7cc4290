/** One imported file kept in the model list. */
export interface ImportedModel {
  /** The file name as imported ("scene.glb"): the list entry and the model's name. */
  name: string;
  bytes: ArrayBuffer;
}

/**
 * The imported files the model dropdown lists (after the built-ins) until the user removes them. One
 * entry per file name: importing a file of the same name again replaces its bytes, keeping its place.
 * Autosaved with the document (the bytes are the same ArrayBuffer the document's model refers to, so
 * IndexedDB's structured clone stores them once).
 */
export class ImportedModels {
  private entries: ImportedModel[] = [];

  get names(): string[] {
    return this.entries.map((e) => e.name);
  }

  get all(): readonly ImportedModel[] {
    return this.entries;
  }

  get(name: string): ImportedModel | undefined {
    return this.entries.find((e) => e.name === name);
  }

  add(name: string, bytes: ArrayBuffer): void {
    const i = this.entries.findIndex((e) => e.name === name);
    if (i >= 0) this.entries[i] = { name, bytes };
    else this.entries.push({ name, bytes });
  }

  /** Whether `name` was listed. */
  remove(name: string): boolean {
    const before = this.entries.length;
    this.entries = this.entries.filter((e) => e.name !== name);
    return this.entries.length !== before;
  }

  /** Replaces the list (restoring a saved session); malformed entries are skipped. */
  replaceAll(list: readonly unknown[]): void {
    this.entries = [];
    for (const e of list) {
      const r = e as Partial<ImportedModel> | null;
      if (r && typeof r.name === 'string' && r.name !== '' && Object.prototype.toString.call(r.bytes) === '[object ArrayBuffer]') {
        this.add(r.name, r.bytes as ArrayBuffer);
      }
    }
  }
}
