// ffd deform without --threads: one thread below MIN_PARALLEL_VERTICES (the pool would cost more
// than it saves), every core from there on.
import { availableParallelism } from 'node:os';
import { describe, expect, it } from 'vitest';
import { defaultCageThreads, defaultThreads, MIN_CAGE_PARALLEL_VERTICES, MIN_PARALLEL_VERTICES } from '../../src/cli/deformCommand.js';

describe('ffd deform default threads', () => {
  it('uses one thread below the size where threads pay, every core from it', () => {
    for (const vertices of [1, 40_000, 1_000_000, MIN_PARALLEL_VERTICES - 1]) expect(defaultThreads(vertices)).toBe(1);
    for (const vertices of [MIN_PARALLEL_VERTICES, 4 * MIN_PARALLEL_VERTICES]) expect(defaultThreads(vertices)).toBe(availableParallelism());
  });

  it('cages: one thread below MIN_CAGE_PARALLEL_VERTICES (far fewer: a cage vertex costs much more), every core from it', () => {
    expect(MIN_CAGE_PARALLEL_VERTICES).toBeLessThan(MIN_PARALLEL_VERTICES);
    for (const vertices of [1, MIN_CAGE_PARALLEL_VERTICES - 1]) expect(defaultCageThreads(vertices)).toBe(1);
    for (const vertices of [MIN_CAGE_PARALLEL_VERTICES, 100 * MIN_CAGE_PARALLEL_VERTICES]) expect(defaultCageThreads(vertices)).toBe(availableParallelism());
  });
});
