import type { Lattice } from '../../../core/index.js';
import { centroid } from '../../shared/latticeEdits.js';
import { latticeQuaternion, type TransformTools } from '../transform/transformTools.js';
import type { SelectionGizmo } from './gizmo.js';

/**
 * Puts the gizmo on the pivot of `selection` (the whole lattice's centroid when editing the rest lattice,
 * the centroid with nothing selected), in world or lattice axes as the orientation setting says. Nothing
 * during a gizmo drag (every step asks): the gizmo stays where the drag began until it ends.
 */
export function placeGizmo(
  gizmo: Pick<SelectionGizmo, 'setSpace' | 'place' | 'dragging'>,
  lattice: Lattice,
  selection: readonly number[],
  restEdit: boolean,
  transforms: Pick<TransformTools, 'settings' | 'pivot'>,
): void {
  if (gizmo.dragging) return;
  const all = restEdit ? Array.from({ length: lattice.count }, (_, i) => i) : selection;
  const local = transforms.settings.orientation === 'local';
  gizmo.setSpace(local ? 'local' : 'world');
  const pivot = restEdit || all.length === 0 ? centroid(lattice, all) : transforms.pivot()?.point ?? null;
  gizmo.place(pivot, local ? latticeQuaternion(lattice) : undefined);
}
