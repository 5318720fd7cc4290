import { FfdError } from '../core/errors.js';

/**
 * A mesh file that cannot be read. An FfdError, so callers catch one class for every bad input;
 * the message names the problem and where (line or byte), never the file name, which the caller
 * (the CLI) knows and prefixes.
 */
export class MeshFormatError extends FfdError {
  constructor(message: string) {
    super(message);
    this.name = 'MeshFormatError';
  }
}
