// Cage deformation on worker threads is bit-identical to one CageBinding of all the points: mean
// value and Green coordinates, two and three threads, chunks cut anywhere, points inside, outside,
// on faces and at cage vertices (the exact-limit paths), shared and plain outputs.
import { afterAll, describe, expect, it } from 'vitest';
import { CageBinding, FfdError, type Cage, type CageCoordinates } from '../../src/core/index.js';
import { ParallelCageEvaluator, isShared, sharedFloat64 } from '../../src/node/index.js';
import { splitCageChunks, MIN_CAGE_CHUNK } from '../../src/node/ParallelCageEvaluator.js';
import { rng } from '../core/helpers.js';
import { bumpySphere, cup, posedBy } from '../core/cage/cages.js';

const two = new ParallelCageEvaluator({ threads: 2, chunkSize: 97 });
const three = new ParallelCageEvaluator({ threads: 3, chunkSize: 131 });
afterAll(() => Promise.all([two.destroy(), three.destroy()]));

/** Random points in [-1.4, 1.4]³ (inside and outside), every cage vertex, and every face's centroid (on the cage). */
function pointsFor(cage: Cage, random: () => number, n: number): Float64Array {
  const v = cage.vertices, t = cage.triangles, out: number[] = [];
  for (let i = 0; i < n; i++) out.push(2.8 * random() - 1.4, 2.8 * random() - 1.4, 2.8 * random() - 1.4);
  out.push(...v);
  for (let f = 0; f < t.length; f += 3) for (let a = 0; a < 3; a++) out.push((v[3 * t[f] + a] + v[3 * t[f + 1] + a] + v[3 * t[f + 2] + a]) / 3);
  return Float64Array.from(out);
}

const bytes = (a: Float64Array) => Buffer.from(a.buffer, a.byteOffset, a.byteLength);

function oneThread(cage: Cage, kind: CageCoordinates, points: Float64Array, posed: Float64Array): Float64Array {
  const out = new Float64Array(points.length);
  CageBinding.bind(cage, points, kind, posed, out);
  return out;
}

const cages: Array<[string, (random: () => number) => Cage]> = [['bumpy sphere', (r) => bumpySphere(r, 1)], ['cup (not star-shaped)', () => cup()]];

describe('ParallelCageEvaluator', () => {
  for (const kind of ['mvc', 'green'] as const) {
    for (const [name, make] of cages) {
      it(`${kind}, ${name}: 2 and 3 threads write the one-thread result bit for bit`, async () => {
        const random = rng(kind === 'mvc' ? 11 : 23);
        const cage = make(random);
        const posed = posedBy(cage, ([x, y, z]) => [x + 0.2 * Math.sin(3 * y), y * (1 + 0.3 * z), z + 0.15 * Math.cos(2 * x)]);
        const points = pointsFor(cage, random, 1500);
        const want = oneThread(cage, kind, points, posed);
        for (const evaluator of [two, three]) {
          const got = new Float64Array(points.length).fill(Number.NaN);
          await evaluator.evaluate(cage, kind, points, posed, got);
          expect(bytes(got).equals(bytes(want))).toBe(true);
        }
        expect(two.workers).toBe(2);
        expect(three.workers).toBe(3);
        // shared arrays are used in place
        const sharedPoints = sharedFloat64(points.length), sharedOut = sharedFloat64(points.length);
        sharedPoints.set(points);
        await two.evaluate(cage, kind, sharedPoints, posed, sharedOut);
        expect(isShared(sharedOut) && bytes(sharedOut).equals(bytes(want))).toBe(true);
      }, 60_000);
    }
  }

  it('refuses what CageBinding refuses, with its messages, before any worker is asked', async () => {
    const cage = cup(), points = pointsFor(cage, rng(5), 400), posed = cage.vertices.slice();
    const fresh = new ParallelCageEvaluator({ threads: 2, chunkSize: 50 });
    const messageOf = async (work: () => unknown) => { try { await work(); } catch (error) { expect(error).toBeInstanceOf(FfdError); return (error as Error).message; } return 'no error'; };
    const cases: Array<[Cage, Float64Array, Float64Array, Float64Array]> = [
      [cage, points, posed.subarray(3), new Float64Array(points.length)],
      [cage, points, posed, new Float64Array(points.length - 3)],
      [{ vertices: cage.vertices, triangles: cage.triangles.subarray(3) }, points, posed, new Float64Array(points.length)],
      [cage, points, posed, points],
    ];
    for (const [c, p, q, o] of cases) {
      const want = await messageOf(() => CageBinding.bind(c, p, 'mvc', q, o));
      expect(want).not.toBe('no error');
      expect(await messageOf(() => fresh.evaluate(c, 'mvc', p, q, o))).toBe(want);
    }
    expect(fresh.workers).toBe(0);
    await fresh.destroy();
  });

  it('splits into about four chunks per thread, none under MIN_CAGE_CHUNK points by default', () => {
    expect(splitCageChunks(MIN_CAGE_CHUNK * 2 - 1, 2)).toHaveLength(1);
    expect(splitCageChunks(100_000, 2)).toHaveLength(8);
    const ranges = splitCageChunks(5 * MIN_CAGE_CHUNK, 4);
    expect(ranges).toHaveLength(5);
    expect(ranges[0][0]).toBe(0);
    expect(ranges.at(-1)![1]).toBe(5 * MIN_CAGE_CHUNK);
  });
});
