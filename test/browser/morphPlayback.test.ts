// The exported GLB played by an engine: three.js's GLTFLoader + AnimationMixer in Chromium, compared
// with the core's poseAt(t) evaluation (float64) at 60+ times per file.
import { existsSync } from 'node:fs';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { FfdBinding, keyWeights, poseAt, type Interpolation, type LatticeAnimation } from '../../src/core/index.js';
import { bakeMorphAnimation, gltfMeshDocument } from '../../src/io/index.js';
import { randomMotion, roundTrip, sphereDocument, validateGlb } from '../io/morphFixtures.js';
import { serveMorphPage, type MorphServer } from './morph/morphServer.js';

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-gpu',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];
const TIMEOUT = 120_000;

interface Playback {
  targets: number;
  relative: boolean;
  targetNames: string[];
  duration: number;
  samples: { t: number; influences: number[]; positions: number[]; normals: number[] }[];
}

interface GpuReadback {
  gl: string;
  renderer: string;
  samples: { t: number; positions: number[]; unwritten: number }[];
}

function coreAt(animation: LatticeAnimation, rest: Float64Array, restNormals: Float64Array, t: number) {
  const pose = poseAt(animation, t);
  const positions = new Float64Array(rest.length), normals = new Float64Array(rest.length);
  FfdBinding.bind(pose, rest, restNormals).evaluate(pose, { positions, normals });
  return { positions, normals };
}

function diagonal(p: Float64Array): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < p.length; v += 3) for (let c = 0; c < 3; c++) { lo[c] = Math.min(lo[c], p[v + c]); hi[c] = Math.max(hi[c], p[v + c]); }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

const angle = (a: ArrayLike<number>, b: ArrayLike<number>, o: number) =>
  Math.acos(Math.min(1, (a[o] * b[o] + a[o + 1] * b[o + 1] + a[o + 2] * b[o + 2]) / Math.hypot(a[o], a[o + 1], a[o + 2]) / Math.hypot(b[o], b[o + 1], b[o + 2])));

const missing = existsSync(CHROMIUM) ? undefined : `no Chromium at ${CHROMIUM}`;

describe.skipIf(missing)('morph-target playback in three.js (Chromium)', () => {
  let server: MorphServer, browser: BrowserContext, page: Page, profile: string;

  beforeAll(async () => {
    server = await serveMorphPage();
    profile = mkdtempSync(join(tmpdir(), 'morph-chromium-'));
    // a fresh profile per run (playwright's way of passing --user-data-dir)
    browser = await chromium.launchPersistentContext(profile, { executablePath: CHROMIUM, headless: true, args: ARGS, timeout: TIMEOUT });
    page = browser.pages()[0] ?? await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(server.url, { timeout: TIMEOUT });
    await page.waitForFunction(() => (window as { morphReady?: boolean }).morphReady === true, undefined, { timeout: TIMEOUT });
    expect(errors).toEqual([]);
  }, TIMEOUT);

  afterAll(async () => {
    await browser?.close();
    await server?.close();
    if (profile) rmSync(profile, { recursive: true, force: true });
  });

  it.each<[Interpolation, number]>([['linear', 1], ['smooth', 1], ['step', 1], ['linear', 0.3]])(
    '%s (lattice over %s of the box): morphed positions within 1e-5 of the bounding diagonal at 60+ times', async (interpolation, region) => {
      const doc = sphereDocument(16, 20);
      const world = gltfMeshDocument(doc);
      const rest = world.positions.slice(), restNormals = world.normals!.slice();
      const animation = randomMotion(rest, 4, interpolation, 21, region);
      const report = bakeMorphAnimation(doc, animation);
      if (region < 1) expect(report.sparseAccessors).toBeGreaterThan(0); // the sparse path is what three reads here
      const { bytes } = await roundTrip(doc);
      expect((await validateGlb(bytes)).numErrors).toBe(0);
      const url = server.put(`${interpolation}-${region}.glb`, bytes);
      const last = animation.keys[animation.keys.length - 1].time;
      const times = [...Array.from({ length: 61 }, (_, s) => (s / 60) * last), ...animation.keys.map((k) => k.time)];
      const played = await page.evaluate(([u, ts]) => (window as unknown as { sampleMorph(u: string, t: number[]): Promise<Playback> }).sampleMorph(u, ts),
        [url, times] as const);
      expect(played.targets).toBe(4);
      expect(played.relative).toBe(true);
      expect(played.targetNames).toEqual(['pose0', 'pose1', 'pose2', 'pose3']);
      expect(played.duration).toBeCloseTo(last, 6);
      expect(played.samples).toHaveLength(times.length);

      const scale = diagonal(rest);
      // the scale of a first-order normal error: how far normals turn from one key to the next
      const keyNormals = animation.keys.map((k) => coreAt(animation, rest, restNormals, k.time).normals);
      let turn = 0;
      for (let k = 0; k + 1 < keyNormals.length; k++) for (let o = 0; o < rest.length; o += 3) turn = Math.max(turn, angle(keyNormals[k], keyNormals[k + 1], o));
      let worstWeight = 0, worstPosition = 0, worstNormal = 0, worstNormalAtKeys = 0, moved = 0;
      for (const sample of played.samples) {
        const weights = keyWeights(new Float64Array(4), animation, sample.t);
        sample.influences.forEach((w, i) => { worstWeight = Math.max(worstWeight, Math.abs(w - weights[i])); });
        const core = coreAt(animation, rest, restNormals, sample.t);
        const onKey = animation.keys.some((k) => k.time === sample.t);
        for (let e = 0; e < core.positions.length; e++) {
          worstPosition = Math.max(worstPosition, Math.abs(sample.positions[e] - core.positions[e]));
          moved = Math.max(moved, Math.abs(core.positions[e] - rest[e]));
        }
        for (let o = 0; o < core.normals.length; o += 3) {
          const a = angle(sample.normals, core.normals, o);
          worstNormal = Math.max(worstNormal, a);
          if (onKey) worstNormalAtKeys = Math.max(worstNormalAtKeys, a);
        }
      }
      console.log(`[morphPlayback] ${interpolation}, region ${region}: ${played.samples.length} times, ${rest.length / 3} vertices; `
        + `position error ${(worstPosition / scale).toExponential(2)} of the diagonal (motion up to ${(moved / scale).toFixed(3)}); `
        + `normal error ${(worstNormal * 180 / Math.PI).toFixed(3)}° between keys (first order; normals turn up to ${(turn * 180 / Math.PI).toFixed(1)}° from key to key), `
        + `${(worstNormalAtKeys * 180 / Math.PI).toExponential(2)}° on keys`);
      expect(moved / scale).toBeGreaterThan(0.01); // it really moves
      expect(worstWeight).toBeLessThan(1e-5); // the mixer's influences are the core's key weights
      expect(worstPosition / scale).toBeLessThan(1e-5);
      expect(worstNormalAtKeys).toBeLessThan(1e-4); // on a key the target is that key's normal exactly (float32)
      // blending normals linearly is first order: well under the turn between neighbouring keys
      expect(worstNormal).toBeLessThan(0.5 * turn);

      // the same file through three.js's morph vertex shader on the GPU (SwiftShader), read back
      const gpu = await page.evaluate(([u, ts]) => (window as unknown as { readbackMorph(u: string, t: number[]): Promise<GpuReadback> }).readbackMorph(u, ts),
        [url, times] as const);
      let worstGpu = 0;
      for (const sample of gpu.samples) {
        expect(sample.unwritten).toBe(0);
        const core = coreAt(animation, rest, restNormals, sample.t).positions;
        for (let e = 0; e < core.length; e++) worstGpu = Math.max(worstGpu, Math.abs(sample.positions[e] - core[e]));
      }
      console.log(`[morphPlayback] ${interpolation}, region ${region}: GPU readback (${gpu.renderer}) at ${gpu.samples.length} times: position error ${(worstGpu / scale).toExponential(2)} of the diagonal`);
      expect(worstGpu / scale).toBeLessThan(1e-5);
    }, TIMEOUT);
});
