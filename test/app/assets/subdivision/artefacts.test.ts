import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { createBuiltinModel, type BuiltinModelName } from '../../../../src/app/assets/builtinModels.js';
import { subdivideGeometry } from '../../../../src/app/assets/subdivide.js';
import { geometryToSubdivisionMesh } from '../../../../src/app/assets/subdivision/geometryAdapter.js';
import { loopSubdivide } from '../../../../src/app/assets/subdivision/loopSubdivide.js';

function parts(name: BuiltinModelName): THREE.BufferGeometry[] {
  return (createBuiltinModel(name).children as THREE.Mesh[]).map((m) => m.geometry);
}

const posKey = (p: ArrayLike<number>, i: number): string => `${p[3 * i]},${p[3 * i + 1]},${p[3 * i + 2]}`;

/** Output vertices grouped by exact position. */
function coincident(g: THREE.BufferGeometry): Map<string, number[]> {
  const p = g.getAttribute('position').array;
  const groups = new Map<string, number[]>();
  for (let i = 0; i < p.length / 3; i++) {
    const key = posKey(p, i);
    groups.set(key, [...(groups.get(key) ?? []), i]);
  }
  return groups;
}

/** Positions where coincident output vertices carry different normals (compared component for component). */
function normalBreaks(g: THREE.BufferGeometry): string[] {
  const n = g.getAttribute('normal').array;
  const out: string[] = [];
  for (const [key, ids] of coincident(g)) {
    const a = 3 * ids[0];
    if (ids.some((i) => n[3 * i] !== n[a] || n[3 * i + 1] !== n[a + 1] || n[3 * i + 2] !== n[a + 2])) out.push(key);
  }
  return out;
}

function faceNormal(p: ArrayLike<number>, a: number, b: number, c: number): [number, number, number] {
  const u = [0, 1, 2].map((k) => p[3 * b + k] - p[3 * a + k]), w = [0, 1, 2].map((k) => p[3 * c + k] - p[3 * a + k]);
  return [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
}

describe.each([['teapot' as const, 2], ['sphere' as const, 2], ['teapot' as const, 1]])('%s at level %i: no artefacts', (name, level) => {
  const inputs = parts(name);
  const outputs = inputs.map((g) => subdivideGeometry(g, level));
  const smooth = inputs.map((g) => subdivideGeometry(g, level, { creaseAngle: 180 }));

  it('welded: every output position belongs to exactly one surface vertex (no unwelded seam duplicates)', () => {
    inputs.forEach((g) => {
      const result = loopSubdivide(geometryToSubdivisionMesh(g).mesh, level);
      const distinct = new Set<string>();
      for (let i = 0; i < result.positions.length / 3; i++) distinct.add(posKey(result.positions, i));
      expect(distinct.size).toBe(result.surfaceVertexCount);
    });
  });

  it('watertight where the input is closed: welded by position, each edge is shared by two faces (borders aside)', () => {
    outputs.forEach((g) => {
      const p = g.getAttribute('position').array;
      const ids = new Map<string, number>();
      const weld = (i: number): number => {
        const k = posKey(p, i);
        if (!ids.has(k)) ids.set(k, ids.size);
        return ids.get(k)!;
      };
      const use = new Map<string, number>();
      const idx = g.index!.array;
      for (let t = 0; t < idx.length; t += 3) {
        for (let k = 0; k < 3; k++) {
          const a = weld(idx[t + k]), b = weld(idx[t + ((k + 1) % 3)]);
          const key = a < b ? `${a},${b}` : `${b},${a}`;
          use.set(key, (use.get(key) ?? 0) + 1);
        }
      }
      const counts = [...use.values()];
      if (name === 'sphere') expect(counts.every((c) => c === 2)).toBe(true);
      // the teapot body and lid are open (rim, spout/handle ends): borders, never three faces on an edge
      else expect(counts.every((c) => c === 1 || c === 2)).toBe(true);
    });
  });

  it('normals are continuous across the former UV seams: coincident vertices have the same normal', () => {
    const breaks = smooth.map(normalBreaks);
    if (name === 'sphere') {
      expect(breaks[0]).toEqual([]);
      expect(normalBreaks(outputs[0])).toEqual([]); // no creases on a sphere at 60° either
    } else {
      // the body has one pinch point, where the handle's open end touches the body (two sheets, two normals)
      expect(breaks[0].length).toBeLessThanOrEqual(1);
      expect(breaks[1]).toEqual([]);
    }
  });

  it('UV seams keep their UVs: some coincident vertices carry different UVs', () => {
    const g = outputs[0];
    const uv = g.getAttribute('uv').array;
    let seams = 0;
    for (const ids of coincident(g).values()) {
      if (ids.some((i) => uv[2 * i] !== uv[2 * ids[0]] || uv[2 * i + 1] !== uv[2 * ids[0] + 1])) seams++;
    }
    expect(seams).toBeGreaterThan(0);
  });

  it('no flipped triangles: each face agrees with its vertex normals and with the input face it came from', () => {
    inputs.forEach((input, part) => {
      const g = outputs[part];
      const p = g.getAttribute('position').array, n = g.getAttribute('normal').array, idx = g.index!.array;
      let flipped = 0;
      for (let t = 0; t < idx.length; t += 3) {
        const f = faceNormal(p, idx[t], idx[t + 1], idx[t + 2]);
        if (Math.hypot(...f) < 1e-12) continue;
        let dot = 0;
        for (let k = 0; k < 3; k++) for (let c = 0; c < 3; c++) dot += f[c] * n[3 * idx[t + k] + c];
        if (dot <= 0) flipped++;
      }
      expect(flipped).toBe(0);
      // ancestors: each non-degenerate input face's children point the same way as it does (on average)
      const ip = input.getAttribute('position').array, ii = input.index!.array;
      const result = loopSubdivide(geometryToSubdivisionMesh(input).mesh, level);
      const kept = result.index.length / 3 / 4 ** level;
      let k = 0, against = 0;
      for (let t = 0; t < ii.length && k < kept; t += 3) {
        const f0 = faceNormal(ip, ii[t], ii[t + 1], ii[t + 2]);
        const a = ii[t], b = ii[t + 1], c = ii[t + 2];
        if (posKey(ip, a) === posKey(ip, b) || posKey(ip, b) === posKey(ip, c) || posKey(ip, c) === posKey(ip, a)) continue;
        const sum = [0, 0, 0];
        for (let child = k * 4 ** level; child < (k + 1) * 4 ** level; child++) {
          const f = faceNormal(result.positions, result.index[3 * child], result.index[3 * child + 1], result.index[3 * child + 2]);
          for (let c2 = 0; c2 < 3; c2++) sum[c2] += f[c2];
        }
        if (Math.hypot(...f0) > 1e-9 && f0[0] * sum[0] + f0[1] * sum[1] + f0[2] * sum[2] <= 0) against++;
        k++;
      }
      expect(k).toBe(kept);
      expect(against).toBe(0);
    });
  });
});

describe('creases and groups', () => {
  it('a box keeps its edges sharp at 60°: corners stay, edges stay straight, faces stay flat', () => {
    const box = new THREE.BoxGeometry(2, 2, 2, 2, 2, 2);
    const out = subdivideGeometry(box, 2);
    const p = out.getAttribute('position').array;
    for (let i = 0; i < p.length / 3; i++) {
      // every point stays on the surface of the cube: at least one coordinate is ±1
      const onFace = [0, 1, 2].some((k) => Math.abs(Math.abs(p[3 * i + k]) - 1) < 1e-6);
      expect(onFace).toBe(true);
    }
    // normals per smoothing group: each of a corner's three faces has its own axis-aligned normal
    const n = out.getAttribute('normal').array;
    for (let i = 0; i < n.length / 3; i++) {
      const axis = [0, 1, 2].filter((k) => Math.abs(Math.abs(n[3 * i + k]) - 1) < 1e-6);
      expect(axis.length).toBe(1);
    }
  });

  it('material groups keep their faces: counts scale by 4^level', () => {
    const box = new THREE.BoxGeometry(1, 1, 1);
    const out = subdivideGeometry(box, 2);
    expect(out.groups.map((g) => [g.start, g.count, g.materialIndex])).toEqual(
      box.groups.map((g) => [g.start * 16, g.count * 16, g.materialIndex]));
  });

  it('hard edges marked in the input are creases whatever their angle', () => {
    // a flat 2×1 grid with its middle line marked hard: the middle line's points stay on x = 1
    const g = new THREE.PlaneGeometry(2, 1, 2, 1);
    const { mesh } = geometryToSubdivisionMesh(g);
    const free = loopSubdivide(mesh, 1);
    const hard = loopSubdivide({ ...mesh, hardEdges: Uint32Array.from([1, 4]) }, 1);
    const xs = (r: { positions: Float32Array }) => Array.from(r.positions.filter((_, i) => i % 3 === 0));
    expect(xs(hard).filter((x) => Math.abs(x) < 1e-7).length).toBeGreaterThan(xs(free).filter((x) => Math.abs(x) < 1e-7).length);
  });
});

describe('teapot lid rim', () => {
  it.each([[1], [2], [3]])('level %i: the lid\'s only border is its rim (40·2^level edges), no seams opened as cracks', (level) => {
    const lid = parts('teapot')[1];
    const result = loopSubdivide(geometryToSubdivisionMesh(lid).mesh, level);
    const use = new Map<string, number>();
    // weld the output by position, as the eye does
    const ids = new Map<string, number>();
    const weld = (i: number): number => {
      const k = posKey(result.positions, i);
      if (!ids.has(k)) ids.set(k, ids.size);
      return ids.get(k)!;
    };
    for (let h = 0; h < result.index.length; h++) {
      const a = weld(result.index[h]), b = weld(result.index[h % 3 === 2 ? h - 2 : h + 1]);
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      use.set(key, (use.get(key) ?? 0) + 1);
    }
    expect([...use.values()].filter((n) => n === 1).length).toBe(40 * 2 ** level);
  });
});

describe('hard edges from split normals (opt-in)', () => {
  it('a flat-shaded icosahedron keeps its facets with hardNormalAngle, and is smoothed without it', () => {
    const flat = new THREE.IcosahedronGeometry(1, 0); // non-indexed, one flat normal per face
    const outside = (g: THREE.BufferGeometry): number => {
      // how far points leave the icosahedron's facets toward its centre (0 when every point stays on a facet)
      const p = g.getAttribute('position').array;
      let worst = 0;
      const faces = flat.getAttribute('position').array;
      for (let i = 0; i < p.length / 3; i++) {
        let best = Infinity;
        for (let t = 0; t < faces.length; t += 9) {
          const n = faceNormal(faces, t / 3, t / 3 + 1, t / 3 + 2);
          const l = Math.hypot(...n);
          const d = ((p[3 * i] - faces[t]) * n[0] + (p[3 * i + 1] - faces[t + 1]) * n[1] + (p[3 * i + 2] - faces[t + 2]) * n[2]) / l;
          best = Math.min(best, Math.abs(d));
        }
        worst = Math.max(worst, best);
      }
      return worst;
    };
    expect(outside(subdivideGeometry(flat, 2, { hardNormalAngle: 10 }))).toBeLessThan(1e-6);
    expect(outside(subdivideGeometry(flat, 2))).toBeGreaterThan(0.05);
  });
});
