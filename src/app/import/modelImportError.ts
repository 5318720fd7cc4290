/** A model file that could not be turned into a usable Group; the message starts with the file name. */
export class ModelImportError extends Error {
  readonly fileName: string;
  /** The message without the file name (what crosses from the import worker). */
  readonly problem: string;
  constructor(fileName: string, problem: string, options?: { cause?: unknown }) {
    super(`${fileName}: ${problem}`, options);
    this.name = 'ModelImportError';
    this.fileName = fileName;
    this.problem = problem;
  }
}

/** Cancel was pressed while a model was being imported or bound: nothing in the scene has changed. */
export class ImportCancelled extends Error {
  constructor() {
    super('import cancelled');
    this.name = 'ImportCancelled';
  }
}

export function describe(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
