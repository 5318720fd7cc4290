export { CpuDeformBackend, type DeformBackend, type DeformBinding } from './DeformBackend.js';
export { ObjectDeformer, collectMeshes, type DeformResult } from './ObjectDeformer.js';
export { LatticeHelper, latticeEdges, type LatticeHelperColors } from './LatticeHelper.js';
export { EvaluationPointsHelper } from './EvaluationPointsHelper.js';
export { volumeColor, volumeColors } from './volumeColors.js';
export { latticeStructureKey } from './latticeKey.js';
export type { ShaderDeformation } from './DeformBackend.js';
export { GpuDeformBackend, gpuDeformSupport, type GpuDeformSupport, type GpuDeformBinding } from './backends/gpu/GpuDeformBackend.js';
export { deformationGlsl, shapeKey as gpuShapeKey, type GpuLatticeShape } from './backends/gpu/deformGlsl.js';
