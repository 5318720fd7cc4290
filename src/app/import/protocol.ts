import type { ImportExtension } from './parseModel.js';
import type { SceneArrays } from '../assets/sceneArrays.js';

/**
 * Messages between the page and the import worker. `parse`: the whole pipeline (OBJ, STL, PLY), the
 * scene comes back as transferred arrays. `check`: only src/io's readability check (glTF, whose loader
 * stays on the page for its textures).
 */
export interface ImportRequest { fileName: string; extension: ImportExtension; bytes: ArrayBuffer; mode: 'parse' | 'check' }

export type ImportReply =
  | { type: 'progress'; fraction: number }
  | { type: 'done'; scene: SceneArrays | null }
  /** `problem` set: a ModelImportError (its text without the file name); else another failure. */
  | { type: 'error'; message: string; problem?: string };
