import type { DeformTarget, LatticeOptions } from '../../core/index.js';
import type { MorphTargetReport } from '../../io/morphTargets.js';
import type { ExportFormat } from './formats.js';
import type { SceneArrays } from '../assets/sceneArrays.js';

/** Messages between the page and the export worker (typed arrays transferred, not copied). */
export type ExportRequest =
  /** A full evaluation of each mesh's rest positions/normals (root space) with the lattice. */
  | { type: 'evaluate'; lattice: LatticeOptions; meshes: { positions: Float32Array; normals: Float32Array | null }[] }
  /** The mesh-only tree, written by three.js's exporter for `format`. */
  | { type: 'scene'; scene: SceneArrays; format: ExportFormat }
  /** An imported file's own bytes deformed through src/io (deformMeshBytes) with the lattice text. */
  | { type: 'imported'; name: string; bytes: ArrayBuffer; lattice: string; format: ExportFormat }
  /**
   * The animated GLB (files/animatedExport.ts): an imported glTF's own `bytes`, or the rest `scene` (its
   * normals computed in the worker) written as GLB, baked with the animation file text.
   */
  | { type: 'animated'; source: { bytes: ArrayBuffer } | { scene: SceneArrays }; animation: string };

export type ExportReply =
  | { type: 'progress'; fraction: number }
  | { type: 'evaluated'; targets: DeformTarget[] }
  /** The file as a Blob made in the worker: the page never copies the bytes (a 50 MB copy is a 100 ms task). */
  | { type: 'written'; blob: Blob }
  | { type: 'baked'; blob: Blob; report: MorphTargetReport; warnings: string[] }
  | { type: 'error'; message: string };
