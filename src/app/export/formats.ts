/** The formats Export writes, and their MIME types (no three.js here: the page's light modules import it). */
export type ExportFormat = 'obj' | 'stl' | 'ply' | 'glb';

export const EXPORT_FORMATS: readonly ExportFormat[] = Object.freeze(['obj', 'stl', 'ply', 'glb']);

export const MIME_TYPES: Record<ExportFormat, string> = {
  obj: 'model/obj',
  stl: 'model/stl',
  ply: 'application/octet-stream',
  glb: 'model/gltf-binary',
};
