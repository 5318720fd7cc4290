import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { agreementCases, fromBase64, type AgreementCase } from './gpu/agreementCases.js';
import { gpuBrowserMissing, openGpuPage, type GpuPage } from './gpu/gpuBrowser.js';
import type { GpuTestPage } from './gpu/page.js';
import type { TfResult } from './gpu/transformFeedback.js';

/**
 * The GPU backend's shader against the core (float64), read back by transform feedback of the very GLSL the
 * material patcher injects, on SwiftShader: positions within 1e-5 of the lattice diagonal, normals within
 * 1e-3 rad, det J of the same sign wherever |det J| > 1e-3; every basis, both outside modes, mixed bases,
 * 16³ Bernstein, 64-point axes, points on faces and knots, a mesh with its own transform, the identity; per-vertex
 * weights × strength (inverted too) and the falloff outside mode (both curves), whose untouched points (c ≤ 0,
 * beyond the falloff distance) must come back as their rest bits; cylinders (full turn, partial span, hollow)
 * and spheres (solid, hollow), keep and extend, with points on and next to the axis, centre, poles, seam,
 * angular knots and span ends (gpu/shapedCases.ts).
 */
const missing = gpuBrowserMissing();

interface Worst { position: number; normal: number; detSign: number; detRel: number; positionOnly: number }

interface Readback { position: Float32Array; normal: Float32Array; detJ: Float32Array; positionOnly: Float32Array }

function decode(r: TfResult): Readback {
  return { position: fromBase64(r.position), normal: fromBase64(r.normal), detJ: fromBase64(r.detJ), positionOnly: fromBase64(r.positionOnly) };
}

function compare(c: AgreementCase, r: Readback): Worst {
  const n = c.job.count;
  let position = 0, normal = 0, detSign = 0, detRel = 0, positionOnly = 0;
  for (let p = 0; p < n; p++) {
    let d2 = 0, o2 = 0;
    for (let a = 0; a < 3; a++) {
      d2 += (r.position[3 * p + a]! - c.position[3 * p + a]!) ** 2;
      o2 += (r.positionOnly[3 * p + a]! - c.position[3 * p + a]!) ** 2;
    }
    position = Math.max(position, Math.sqrt(d2) / c.diagonal);
    positionOnly = Math.max(positionOnly, Math.sqrt(o2) / c.diagonal);
    const ax = r.normal[3 * p]!, ay = r.normal[3 * p + 1]!, az = r.normal[3 * p + 2]!;
    const bx = c.normal[3 * p]!, by = c.normal[3 * p + 1]!, bz = c.normal[3 * p + 2]!;
    const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    const angle = Math.atan2(Math.hypot(cx, cy, cz), ax * bx + ay * by + az * bz);
    normal = Math.max(normal, Number.isNaN(angle) ? Infinity : angle);
    const dg = r.detJ[p]!, dc = c.detJ[p]!;
    if (Math.abs(dc) > 1e-3 && Math.sign(dg) !== Math.sign(dc)) detSign++;
    detRel = Math.max(detRel, Math.abs(dg - dc) / Math.max(1, Math.abs(dc)));
  }
  return { position, normal, detSign, detRel, positionOnly };
}

describe.skipIf(missing !== undefined)('GPU backend agrees with the core (transform feedback on SwiftShader)', () => {
  let gpu: GpuPage;
  const cases = agreementCases();
  beforeAll(async () => { gpu = await openGpuPage(); }, 120_000);
  const lines: string[] = [];
  afterAll(async () => {
    await gpu?.close();
    if (lines.length) console.log(`GPU vs core, worst per case:\n${lines.join('\n')}`);
  });

  it.each(cases.map((c) => [c.name, c] as const))('%s', async (_name, c) => {
    const result = await gpu.page.evaluate((job) => (window as unknown as { __gpu: GpuTestPage }).__gpu.transformFeedback(job), c.job);
    const back = decode(result);
    const worst = compare(c, back);
    expect(worst.position, 'position error / lattice diagonal').toBeLessThanOrEqual(1e-5);
    expect(worst.positionOnly, 'shadow-pass position error / lattice diagonal').toBeLessThanOrEqual(1e-5);
    expect(worst.normal, 'normal angle (rad)').toBeLessThanOrEqual(1e-3);
    expect(worst.detSign, 'points where det J has the other sign').toBe(0);
    expect(gpu.errors).toEqual([]);
    // weights 0 (or inverted 1), strength ≤ 0, beyond the falloff distance or a keep box: the rest attributes, bit for bit
    const rest = fromBase64(c.job.position);
    const moved = c.untouched.filter((p) => [0, 1, 2].some((a) => !Object.is(back.position[3 * p + a], rest[3 * p + a])
      || !Object.is(back.positionOnly[3 * p + a], rest[3 * p + a])));
    expect(moved, 'untouched points the shader moved').toEqual([]);
    if (c.name.startsWith('rest')) {
      // the rest lattice is the identity: D is exactly 0, so the positions are the rest attributes bit for bit
      expect(back.position).toEqual(fromBase64(c.job.position));
    }
    lines.push(`  ${c.name}: pos ${worst.position.toExponential(2)}, shadow pos ${worst.positionOnly.toExponential(2)}, normal ${worst.normal.toExponential(2)} rad, det J rel ${worst.detRel.toExponential(2)}; compile ${result.compileMs.toFixed(0)} ms, run ${result.runMs.toFixed(0)} ms`);
  }, 120_000);
});
