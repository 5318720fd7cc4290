import { describe, expect, it } from 'vitest';
import { BRUSH_CURVES, DEFAULT_BRUSH, effectiveMode, falloff, Stroke, vertexNeighbours, type BrushSettings, type DabHits } from '../../../../src/app/tools/paint/brush.js';

const hitsOf = (pairs: [number, number][]): DabHits => ({
  count: pairs.length, vertex: Int32Array.from(pairs.map((p) => p[0])), t: Float32Array.from(pairs.map((p) => p[1])),
});
const brush = (b: Partial<BrushSettings>): BrushSettings => ({ ...DEFAULT_BRUSH, curve: 'constant', ...b });

describe('falloff', () => {
  it('is 1 at the centre and 0 at and past the rim, decreasing between (but constant)', () => {
    for (const c of BRUSH_CURVES) {
      expect(falloff(c, 0)).toBe(1);
      expect(falloff(c, 1)).toBe(0);
      expect(falloff(c, 2)).toBe(0);
      if (c === 'constant') continue;
      let prev = 1;
      for (let t = 0.05; t < 1; t += 0.05) { const f = falloff(c, t); expect(f).toBeLessThanOrEqual(prev); prev = f; }
    }
  });
  it('smooth is C¹: flat at both ends', () => {
    const h = 1e-6;
    expect((falloff('smooth', h) - falloff('smooth', 0)) / h).toBeCloseTo(0, 4);
    expect((falloff('smooth', 1) - falloff('smooth', 1 - h)) / h).toBeCloseTo(0, 4);
    expect(falloff('smooth', 0.5)).toBeCloseTo(0.5, 12);
  });
});

describe('Stroke', () => {
  it('add and subtract do not accumulate past the strength within one stroke', () => {
    const values = new Float32Array([0.2, 0.2, 0.9]);
    const stroke = new Stroke(values);
    const b = brush({ mode: 'add', strength: 0.3 });
    for (let k = 0; k < 5; k++) stroke.dab(hitsOf([[0, 0], [2, 0]]), b, false, null, () => {});
    expect(values[0]).toBeCloseTo(0.5, 6);
    expect(values[1]).toBeCloseTo(0.2, 6); // not under the brush
    expect(values[2]).toBe(1); // clamped
    const again = new Stroke(values); // a second stroke adds again
    again.dab(hitsOf([[0, 0]]), b, false, null, () => {});
    expect(values[0]).toBeCloseTo(0.8, 6);
  });

  it('a stronger dab later in the stroke wins; the falloff scales the change', () => {
    const values = new Float32Array([1, 1]);
    const stroke = new Stroke(values);
    const b = brush({ mode: 'subtract', strength: 1, curve: 'linear' });
    stroke.dab(hitsOf([[0, 0.75], [1, 0.5]]), b, false, null, () => {});
    expect(values[0]).toBeCloseTo(0.75, 6);
    stroke.dab(hitsOf([[0, 0.25]]), b, false, null, () => {});
    expect(values[0]).toBeCloseTo(0.25, 6);
    stroke.dab(hitsOf([[0, 0.9]]), b, false, null, () => {}); // weaker: no change
    expect(values[0]).toBeCloseTo(0.25, 6);
    expect(stroke.written).toEqual([0, 1]);
  });

  it('Ctrl swaps add and subtract, and set paints 1 − weight', () => {
    expect(effectiveMode('add', true).mode).toBe('subtract');
    expect(effectiveMode('subtract', true).mode).toBe('add');
    const values = new Float32Array([0.5, 0.5]);
    new Stroke(values).dab(hitsOf([[0, 0]]), brush({ mode: 'add', strength: 0.25 }), true, null, () => {});
    expect(values[0]).toBeCloseTo(0.25, 6);
    new Stroke(values).dab(hitsOf([[1, 0]]), brush({ mode: 'set', strength: 1, weight: 0.2 }), true, null, () => {});
    expect(values[1]).toBeCloseTo(0.8, 6);
  });

  it('set moves towards the weight by strength × falloff', () => {
    const values = new Float32Array([1]);
    new Stroke(values).dab(hitsOf([[0, 0]]), brush({ mode: 'set', strength: 0.5, weight: 0 }), false, null, () => {});
    expect(values[0]).toBeCloseTo(0.5, 6);
  });

  it('blur moves each weight towards the mean under the brush; smooth towards its neighbours', () => {
    const values = new Float32Array([0, 1, 1, 1]);
    new Stroke(values).dab(hitsOf([[0, 0], [1, 0], [2, 0], [3, 0]]), brush({ mode: 'blur', strength: 1 }), false, null, () => {});
    for (const w of values) expect(w).toBeCloseTo(0.75, 6);
    // a strip 0-1-2-3: smoothing vertex 1 at full strength gives the mean of 0 and 2
    const strip = new Float32Array([0, 1, 0.5, 0.5]);
    const n = vertexNeighbours([0, 1, 2, 1, 2, 3], 4);
    new Stroke(strip).dab(hitsOf([[0, 0]]), brush({ mode: 'smooth', strength: 1 }), false, n, () => {});
    expect(strip[0]).toBeCloseTo(0.75, 6); // neighbours 1 and 2: (1 + 0.5) / 2
  });

  it('reports each changed vertex and leaves the others', () => {
    const values = new Float32Array([1, 0, 1]);
    const wrote: number[] = [];
    new Stroke(values).dab(hitsOf([[0, 0], [1, 0]]), brush({ mode: 'subtract', strength: 1 }), false, null, (v) => wrote.push(v));
    expect(wrote).toEqual([0]); // vertex 1 was already 0
  });
});

describe('vertexNeighbours', () => {
  it('gives each vertex its 1-ring once, as a brute-force scan does', () => {
    const index = [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1, 5, 6, 7];
    const n = vertexNeighbours(index, 9);
    for (let v = 0; v < 9; v++) {
      const want = new Set<number>();
      for (let t = 0; t < index.length; t += 3) {
        const tri = index.slice(t, t + 3);
        if (tri.includes(v)) for (const u of tri) if (u !== v) want.add(u);
      }
      const got = Array.from(n.list.subarray(n.start[v]!, n.start[v + 1]!));
      expect(new Set(got)).toEqual(want);
      expect(got.length).toBe(want.size);
    }
  });
});
