import { expect } from 'vitest';
import { FfdError } from '../../src/core/index.js';

/** The message of the FfdError `work` throws (fails the test when it throws anything else, or nothing). */
export function ffdErrorMessage(work: () => unknown): string {
  try {
    work();
  } catch (error) {
    expect(error).toBeInstanceOf(FfdError);
    return (error as Error).message;
  }
  throw new Error('expected an FfdError');
}
