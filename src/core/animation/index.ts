// Motion: lattice poses on a timeline (the animation document, its file, evaluation and key edits).
export { createAnimation, checkAnimation, validateAnimation, keyLattice, keyName, animationRange, restShape, INTERPOLATIONS } from './animation.js';
export type { Interpolation, AnimationKey, LatticeAnimation, AnimationOptions } from './animation.js';
export { keyWeights, keyTangent } from './keyWeights.js';
export { poseAt, posePointsAt, applyPoseAt } from './poseAt.js';
export { setKey, moveKey, deleteKey, renameKey, withInterpolation, withFps, keyIndexAt, KEY_TIME_EPSILON } from './keyEdits.js';
export { resampleAnimation, reshapeAnimation } from './resampleAnimation.js';
export {
  animationToJson, animationFromJson, stringifyAnimation, parseAnimation, ANIMATION_FORMAT, ANIMATION_VERSION,
} from './animationJson.js';
export type { AnimationJson, AnimationKeyJson } from './animationJson.js';
