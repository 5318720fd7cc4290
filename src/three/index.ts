export { CpuDeformBackend, type DeformBackend, type DeformBinding } from './DeformBackend.js';
export { ObjectDeformer, type DeformResult } from './ObjectDeformer.js';
export { collectMeshes } from './boundMesh.js';
export { LatticeHelper, latticeEdges, type LatticeHelperColors } from './LatticeHelper.js';
export { EvaluationPointsHelper } from './EvaluationPointsHelper.js';
export { volumeColor, volumeColors } from './volumeColors.js';
/** The core's shapeKey under the name this module has always exported it by. */
export { shapeKey as latticeStructureKey } from '../core/shapeKey.js';
export type { ShaderDeformation } from './DeformBackend.js';
export { GpuDeformBackend, gpuDeformSupport, type GpuDeformSupport, type GpuDeformBinding } from './backends/gpu/GpuDeformBackend.js';
export { deformationGlsl, programKey as gpuProgramKey, type GpuLatticeShape } from './backends/gpu/deformGlsl.js';
