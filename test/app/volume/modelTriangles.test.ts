import * as THREE from 'three';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { meshVolume } from '../../../src/core/index.js';
import { modelTriangles, snapToGrid } from '../../../src/app/volume/modelTriangles.js';
import { createSceneOf, loadModelContent } from '../../../src/app/scene/loadModel.js';
import { restPositionsOf } from '../../../src/app/scene/sceneObjects.js';
import type { SceneObjectEntry } from '../../../src/app/document/document.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

describe('snapToGrid (welding three.js seams for the volume code)', () => {
  it('makes three.js UV spheres closed (their seam misses by rounding) and keeps the volume', () => {
    const g = new THREE.SphereGeometry(1, 48, 24);
    const raw = g.getAttribute('position').array as Float32Array;
    const index = g.index!.array;
    expect(meshVolume(raw, index).closed).toBe(false);
    const welded = meshVolume(snapToGrid(raw), index);
    expect(welded.closed).toBe(true);
    expect(Math.abs(welded.volume - meshVolume(raw, index).volume) / welded.volume).toBeLessThan(1e-5);
  });

  it('moves no coordinate by more than half a grid step (2^-21 of the size, plus float32 rounding)', () => {
    fc.assert(fc.property(fc.array(fc.float({ min: -100, max: 100, noNaN: true }), { minLength: 6, maxLength: 60 }), (values) => {
      const n = values.length - (values.length % 3);
      const p = Float32Array.from(values.slice(0, n));
      const out = snapToGrid(p);
      let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < n; i += 3) for (let a = 0; a < 3; a++) { lo[a] = Math.min(lo[a]!, p[i + a]!); hi[a] = Math.max(hi[a]!, p[i + a]!); }
      const size = Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!);
      for (let i = 0; i < n; i++) expect(Math.abs(out[i]! - p[i]!)).toBeLessThanOrEqual(size * 2 ** -21 + Math.abs(p[i]!) * 2 ** -23 + 1e-30);
    }));
  });
});

describe('modelTriangles of a scene of several objects', () => {
  it('gives each object the index range of its own triangles (its vertices, its rest volume)', async () => {
    const entries: SceneObjectEntry[] = [
      { id: 'o1', ref: { kind: 'builtin', name: 'box' }, visible: true },
      { id: 'o2', ref: { kind: 'builtin', name: 'sphere', detail: 400 }, visible: true, offset: [2.5, 0, 0] },
      { id: 'o3', ref: { kind: 'builtin', name: 'teapot' }, visible: true, offset: [5, 0, 0] },
    ];
    const model = createSceneOf(await Promise.all(entries.map(async (entry) => ({ entry, content: await loadModelContent(entry.ref) }))), 0, new CpuDeformBackend());
    const t = modelTriangles(model);
    expect(t.objects!.map((o) => o.id)).toEqual(['o1', 'o2', 'o3']);
    expect(t.objects![0]!.start).toBe(0);
    expect(t.objects!.at(-1)!.end).toBe(t.index.length);
    let vertexBase = 0;
    for (const [i, o] of t.objects!.entries()) {
      if (i > 0) expect(o.start).toBe(t.objects![i - 1]!.end);
      // the range names exactly that object's vertices, and its volume is that object's alone
      const own = restPositionsOf(model, [o.id]);
      const range = t.index.subarray(o.start, o.end);
      expect([o.firstVertex, o.endVertex]).toEqual([vertexBase, vertexBase + own.length / 3]);
      expect(Math.min(...range)).toBe(vertexBase);
      expect(Math.max(...range)).toBe(vertexBase + own.length / 3 - 1);
      const local = Uint32Array.from(range, (v) => v - vertexBase);
      expect(meshVolume(t.rest, range).volume).toBe(meshVolume(own, local).volume);
      vertexBase += own.length / 3;
    }
    // one object: no ranges (the model is the object)
    expect(modelTriangles(createSceneOf([{ entry: entries[0]!, content: await loadModelContent(entries[0]!.ref) }], 0, new CpuDeformBackend())).objects).toBeUndefined();
  });
});
