// Mesh and point formats: pure parsers/writers that keep everything but the coordinates.
export { MeshFormatError } from './formatError.js';
export type { MeshDocument, EncodableMeshDocument, NormalRefs } from './meshDocument.js';
export {
  meshFormatOf, isGltfFormat, meshFormatFamily, parseMeshBytes, MESH_EXTENSIONS, SURFACE_FORMATS, SURFACE_EXTENSIONS,
  type MeshFormat, type ByteMeshFormat,
} from './meshFormat.js';
export { ObjDocument, parseObj, readObjPositions } from './obj.js';
export { XyzDocument, parseXyz, readXyzPositions } from './xyz.js';
export { parseStl, readStlPositions, detectStlFlavour, type StlDocument, type StlFlavour } from './stl.js';
export { AsciiStlDocument, parseAsciiStl } from './stlAscii.js';
export { BinaryStlDocument, parseBinaryStl } from './stlBinary.js';
export { PlyDocument, parsePly, readPlyPositions } from './ply.js';
export type { PlyHeader, PlyElement, PlyProperty, PlyFormat } from './plyHeader.js';
export type { PlyScalarType } from './plyTypes.js';
export { GltfMeshDocument, gltfMeshDocument, readGltfPositions } from './gltf.js';
export {
  parseGltfContainer, checkDecodableExtensions, externalResources, relativeResourcePath, resourceUri, checkDeclaredSizes,
  GLB_BIN_RESOURCE, type GltfJson, type ExternalResource,
} from './gltfJson.js';
export { bytesToLatin1, latin1ToBytes } from './latin1.js';
export { deformMesh, deformMeshWith, type FullEvaluation } from './deformMesh.js';
export { readMeshBytes, deformMeshBytes, encodeGlb, gltfIO, type MeshBytes } from './meshBytes.js';
export { addMorphTargets, type MorphTargetOptions, type MorphTargetReport } from './morphTargets.js';
export { addMorphAnimation, type MorphAnimationOptions } from './morphAnimation.js';
export { bakeMorphAnimation, type MorphBakeOptions } from './morphBake.js';
export { addLatticeSkin, type LatticeSkinOptions, type LatticeSkinReport } from './latticeSkin.js';
export { withWeights, defaultWeightsName, type WeightsOutput } from './weightsOutput.js';
export { setGltfWeights, GLTF_WEIGHT_ATTRIBUTE } from './gltfWeights.js';
export { writePlyWeights, readPlyWeights, PLY_WEIGHT_PROPERTY } from './plyWeights.js';
export { parseWeightsText, stringifyWeightsText } from './weightsText.js';
export { readObjCage, writeObjCage } from './objCage.js';
