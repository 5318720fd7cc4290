import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { DEFAULT_TOOLS, toolSettingsFrom, toolSettingsRecord, type ToolSettings } from '../../../src/app/tools/toolSettings.js';
import { FALLOFF_SHAPES } from '../../../src/app/pointEdit/falloff.js';
import { PIVOT_MODES } from '../../../src/app/tools/transform/transformSettings.js';

const custom: ToolSettings = {
  transform: { proportional: true, falloff: 'linear', radius: 0.75, pivot: 'cursor', orientation: 'local' },
  cursor: [0.5, -1, 2],
  gizmoMode: 'scale',
};

describe('toolSettingsFrom', () => {
  it('reads back what toolSettingsRecord wrote (through a structured clone, as IndexedDB stores it)', () => {
    expect(toolSettingsFrom(structuredClone(toolSettingsRecord(custom)))).toEqual(custom);
  });

  it('gives the defaults for a state saved before tool settings existed', () => {
    for (const old of [undefined, null, {}, 'text', 3, []]) expect(toolSettingsFrom(old)).toEqual(DEFAULT_TOOLS);
  });

  it('falls back field by field: a bad value loses only itself', () => {
    const bad = {
      transform: { proportional: 'yes', falloff: 'gaussian', radius: -2, pivot: 'active', orientation: 'view' },
      cursor: [0, Number.NaN, 1],
      gizmoMode: 'shear',
    };
    expect(toolSettingsFrom(bad)).toEqual(DEFAULT_TOOLS);
    expect(toolSettingsFrom({ ...bad, gizmoMode: 'rotate' }).gizmoMode).toBe('rotate');
    expect(toolSettingsFrom({ transform: { ...bad.transform, radius: 1.5 } }).transform.radius).toBe(1.5);
    expect(toolSettingsFrom({ transform: { radius: Infinity } }).transform.radius).toBe(0);
    expect(toolSettingsFrom({ cursor: [1, 2] }).cursor).toEqual([0, 0, 0]);
    expect(toolSettingsFrom({ cursor: [1, 2, '3'] }).cursor).toEqual([0, 0, 0]);
  });

  it('never throws and always returns valid settings, whatever the record holds', () => {
    fc.assert(fc.property(fc.anything(), fc.anything(), fc.anything(), (transform, cursor, gizmoMode) => {
      const t = toolSettingsFrom({ transform, cursor, gizmoMode });
      expect(typeof t.transform.proportional).toBe('boolean');
      expect(FALLOFF_SHAPES).toContain(t.transform.falloff);
      expect(PIVOT_MODES).toContain(t.transform.pivot);
      expect(['world', 'local']).toContain(t.transform.orientation);
      expect(t.transform.radius >= 0 && Number.isFinite(t.transform.radius)).toBe(true);
      expect(t.cursor.every(Number.isFinite)).toBe(true);
      expect(['translate', 'rotate', 'scale']).toContain(t.gizmoMode);
    }));
  });

  it('a copy, not a reference: later edits of the live settings do not change the record', () => {
    const live: ToolSettings = toolSettingsRecord(custom);
    const record = toolSettingsRecord(live);
    live.transform.radius = 9;
    live.cursor[0] = 9;
    expect(record).toEqual(custom);
  });
});
