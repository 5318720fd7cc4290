import * as THREE from 'three';
import { WEIGHT_ATTRIBUTE } from './weightAttribute.js';

/**
 * The weight heat map (Blender's ramp: 0 blue, 0.25 cyan, 0.5 green, 0.75 yellow, 1 red) as the diffuse
 * colour of a lit standard material, so the shading still shows the form. It reads the `_weight`
 * attribute; its own onBeforeCompile runs before the GPU backend's patch (materialPatcher keeps it),
 * and it only adds lines after chunks the patch leaves in place.
 */
export function createHeatMaterial(): THREE.MeshStandardMaterial {
  const m = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.65, metalness: 0, side: THREE.DoubleSide });
  m.name = 'weight heat map';
  m.onBeforeCompile = (shader) => {
    shader.vertexShader = `attribute float ${WEIGHT_ATTRIBUTE};\nvarying float vHeatWeight;\n${shader.vertexShader}`
      .replace('#include <color_vertex>', `#include <color_vertex>\nvHeatWeight = ${WEIGHT_ATTRIBUTE};`);
    shader.fragmentShader = `varying float vHeatWeight;\n${HEAT_GLSL}\n${shader.fragmentShader}`
      .replace('#include <color_fragment>', '#include <color_fragment>\ndiffuseColor.rgb *= heatColor(vHeatWeight);');
  };
  m.customProgramCacheKey = () => 'latticework-heat';
  return m;
}

const HEAT_GLSL = `vec3 heatColor(float w) {
  w = clamp(w, 0.0, 1.0);
  return clamp(vec3(4.0 * w - 2.0, w < 0.5 ? 4.0 * w : 4.0 - 4.0 * w, 2.0 - 4.0 * w), 0.0, 1.0);
}`;

/** The same ramp on the CPU (tests read a pixel against it). */
export function heatColor(w: number): [number, number, number] {
  const c = (x: number) => Math.min(1, Math.max(0, x));
  w = c(w);
  return [c(4 * w - 2), c(w < 0.5 ? 4 * w : 4 - 4 * w), c(2 - 4 * w)];
}
