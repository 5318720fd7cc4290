import { describe, expect, it } from 'vitest';
import { FfdBinding, Lattice, latticeToJson, parseLattice, stringifyLattice, type Vec3 } from '../../src/core/index.js';

const frame = { origin: [0, 0, 0] as Vec3, axes: [[2, 0, 0], [0, 1, 0], [0.2, 0, 1]] as [Vec3, Vec3, Vec3] };

describe('lattice JSON: the falloff outside mode', () => {
  it('round-trips outside "falloff" with its distance and curve, and binds the same', () => {
    const l = new Lattice({ frame, counts: [3, 2, 2], outside: 'falloff', falloff: { distance: 0.5, curve: 'linear' } });
    l.setPoint(1, [1, 0.3, -0.2]);
    const text = stringifyLattice(l);
    expect(JSON.parse(text).falloff).toEqual({ distance: 0.5, curve: 'linear' });
    const back = parseLattice(text);
    expect(back.outside).toBe('falloff');
    expect(back.falloff).toEqual({ distance: 0.5, curve: 'linear' });
    expect(stringifyLattice(back)).toBe(text);
    expect(FfdBinding.bind(l, [0, 0, 0]).fits(back)).toBe(true);
    expect(FfdBinding.bind(l, [0, 0, 0]).fits(back.with({ falloff: { distance: 0.6 } }))).toBe(false);
  });

  it('keep and extend files have no falloff field (the keys of version 1, in order)', () => {
    for (const outside of ['keep', 'extend'] as const) {
      expect(Object.keys(latticeToJson(new Lattice({ frame, counts: [2, 2, 2], outside })))).toEqual(
        ['format', 'version', 'origin', 'axes', 'counts', 'basis', 'outside', 'points']);
    }
  });

  it('says so on an unknown outside mode, a falloff mode without its field, and a stray falloff field', () => {
    const json = (extra: Record<string, unknown>) => JSON.stringify({ ...latticeToJson(new Lattice({ frame, counts: [2, 2, 2] })), ...extra });
    expect(() => parseLattice(json({ outside: 'fade' }), 'L.json')).toThrow(/^L\.json: outside: unknown outside mode "fade" \(this reader knows "keep", "extend", "falloff"\)/);
    expect(() => parseLattice(json({ outside: 'falloff' }), 'L.json')).toThrow(/^L\.json: falloff: the "falloff" outside mode needs/);
    expect(() => parseLattice(json({ outside: 'falloff', falloff: { distance: -1 } }), 'L.json')).toThrow(/^L\.json: falloff\.distance/);
    expect(() => parseLattice(json({ outside: 'keep', falloff: { distance: 1 } }), 'L.json')).toThrow(/^L\.json: falloff: only for outside "falloff"/);
  });
});
