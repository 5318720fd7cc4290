import type { Lattice } from '../../core/index.js';
import type { SceneModel } from '../model/sceneModel.js';
import type { StatsOverlay } from './stats.js';

/** The stats line's sizes: the model's vertices and meshes, the lattice's control points (0 without them). */
export function showSizes(stats: Pick<StatsOverlay, 'vertices' | 'meshes' | 'controlPoints' | 'render'>, model: SceneModel | null, lattice: Lattice | null): void {
  stats.vertices = model?.deformer.vertexCount ?? 0;
  stats.meshes = model?.deformer.meshCount ?? 0;
  stats.controlPoints = lattice?.count ?? 0;
  stats.render();
}
