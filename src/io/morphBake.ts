// Bakes a lattice animation into a glTF document: morph targets (morphTargets.ts) and the weights
// animation that plays them (morphAnimation.ts).
import type { Document } from '@gltf-transform/core';
import type { LatticeAnimation } from '../core/animation/animation.js';
import { addMorphAnimation, checkMorphAnimation } from './morphAnimation.js';
import { addMorphTargets, type MorphTargetOptions, type MorphTargetReport } from './morphTargets.js';

export interface MorphBakeOptions extends MorphTargetOptions {
  /** Name of the glTF animation (default "lattice"). */
  animationName?: string;
}

export function bakeMorphAnimation(document: Document, animation: LatticeAnimation, options: MorphBakeOptions = {}): MorphTargetReport {
  checkMorphAnimation(animation); // before the targets, so a refused animation leaves the document alone
  const report = addMorphTargets(document, animation, options);
  const gltfAnimation = addMorphAnimation(document, animation, { name: options.animationName });
  if (gltfAnimation.listChannels().length === 0) report.warnings.push('no node shows a mesh with the morph targets: the animation has no channel');
  return report;
}
