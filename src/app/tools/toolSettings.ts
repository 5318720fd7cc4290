import type { Vec3 } from '../../core/index.js';
import type { GizmoMode, SelectionGizmo } from './gizmo/gizmo.js';
import type { TransformTools } from './transform/transformTools.js';
import { FALLOFF_SHAPES, type FalloffShape } from '../pointEdit/falloff.js';
import { DEFAULT_TRANSFORM, PIVOT_MODES, type Orientation, type PivotMode, type TransformSettings } from './transform/transformSettings.js';

/**
 * The tool settings the autosave keeps (Blender keeps them in the .blend, outside the undo history):
 * the transform settings, the 3D cursor and the gizmo mode. Changing them is never an undo step.
 */
export interface ToolSettings {
  transform: TransformSettings;
  cursor: Vec3;
  gizmoMode: GizmoMode;
}

export const GIZMO_MODES: readonly GizmoMode[] = ['translate', 'rotate', 'scale'];
const ORIENTATIONS: readonly Orientation[] = ['world', 'local'];

export const DEFAULT_TOOLS: ToolSettings = { transform: { ...DEFAULT_TRANSFORM }, cursor: [0, 0, 0], gizmoMode: 'translate' };

/** A plain copy of `tools` for the saved state (no references into the live settings). */
export function toolSettingsRecord(tools: ToolSettings): ToolSettings {
  return { transform: { ...tools.transform }, cursor: [...tools.cursor], gizmoMode: tools.gizmoMode };
}

/**
 * Reads tool settings from a saved state, field by field: a missing or bad value (a record from an older
 * editor, a hand-edited one) falls back to its default and never fails the load.
 */
export function toolSettingsFrom(value: unknown): ToolSettings {
  const v = isRecord(value) ? value : {};
  const t = isRecord(v.transform) ? v.transform : {};
  const d = DEFAULT_TRANSFORM;
  const transform: TransformSettings = {
    proportional: typeof t.proportional === 'boolean' ? t.proportional : d.proportional,
    falloff: oneOf<FalloffShape>(t.falloff, FALLOFF_SHAPES, d.falloff),
    // 0 is "not set" (a third of the lattice); a negative, infinite or non-number radius is not one
    radius: typeof t.radius === 'number' && Number.isFinite(t.radius) && t.radius >= 0 ? t.radius : d.radius,
    pivot: oneOf<PivotMode>(t.pivot, PIVOT_MODES, d.pivot),
    orientation: oneOf<Orientation>(t.orientation, ORIENTATIONS, d.orientation),
  };
  const c = v.cursor;
  const cursor: Vec3 = Array.isArray(c) && c.length === 3 && c.every((x) => typeof x === 'number' && Number.isFinite(x))
    ? [c[0], c[1], c[2]] : [...DEFAULT_TOOLS.cursor];
  return { transform, cursor, gizmoMode: oneOf<GizmoMode>(v.gizmoMode, GIZMO_MODES, DEFAULT_TOOLS.gizmoMode) };
}

function oneOf<T extends string>(value: unknown, allowed: readonly T[], fallback: T): T {
  return typeof value === 'string' && (allowed as readonly string[]).includes(value) ? value as T : fallback;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** The tool settings in use now (the live objects; toolSettingsRecord copies them). */
export function currentToolSettings(transforms: Pick<TransformTools, 'settings' | 'cursor'>, gizmo: Pick<SelectionGizmo, 'mode'>): ToolSettings {
  return { transform: transforms.settings, cursor: transforms.cursor.position, gizmoMode: gizmo.mode };
}

/** Restored tool settings (a reload) onto the tools: the panel and the toolbar show them on the next refresh. */
export function adoptToolSettings(tools: ToolSettings, transforms: Pick<TransformTools, 'adoptSettings'>, gizmo: Pick<SelectionGizmo, 'setMode'>): void {
  gizmo.setMode(tools.gizmoMode);
  transforms.adoptSettings(tools.transform, tools.cursor);
}
