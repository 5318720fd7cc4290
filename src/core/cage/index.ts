export { makeCage, validateCage, flipCage, triangulateFaces, cageDiagonal, checkPosed } from './cage.js';
export type { Cage } from './cage.js';
export { boxCage, boxGrid, MAX_BOX_RESOLUTION } from './boxCage.js';
export type { BoxCageOptions } from './boxCage.js';
export { CageBinding, CAGE_COORDINATES, CAGE_BYTES_PER_POINT } from './cageBinding.js';
export type { CageCoordinates } from './cageBinding.js';
export { mvcWeightsReference, mvcDeformReference, MVC_EPSILON } from './mvcReference.js';
export { greenCoordinatesReference, greenDeformReference, greenStretchReference, GREEN_EPSILON } from './greenReference.js';
export type { GreenCoordinates } from './greenReference.js';
