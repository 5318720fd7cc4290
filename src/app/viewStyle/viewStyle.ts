import * as THREE from 'three';
import type { Lattice } from '../../core/index.js';
import type { EvaluationPointsHelper } from '../../three/EvaluationPointsHelper.js';
import type { LatticeHelper } from '../../three/LatticeHelper.js';
import type { SceneModel } from '../model/sceneModel.js';
import { createHeatMaterial } from '../weights/heatMaterial.js';
import { DEFAULT_VIEW, VOLUME_COLOR_RANGE, type ViewSettings } from './viewSettings.js';

/** The material settings the view overrides, as the model brought them. */
interface MaterialLook { opacity: number; transparent: boolean; depthWrite: boolean; wireframe: boolean }

/** The helpers the view settings style besides the model. */
export interface StyledHelpers {
  readonly lattice: LatticeHelper;
  readonly evalPoints: EvaluationPointsHelper;
}

/**
 * Applies the view settings (x-ray opacity, wireframe, volume colours, helper visibility) on top of each
 * model material's own look, which it remembers the first time it touches a material so exports and
 * "off" get the model's own settings back.
 */
export class ViewStyle {
  readonly settings: ViewSettings = { ...DEFAULT_VIEW };
  private readonly helpers: StyledHelpers;
  private readonly volumeMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.6, metalness: 0, side: THREE.DoubleSide });
  private readonly heatMaterial = createHeatMaterial();
  private readonly looks = new WeakMap<THREE.Material, MaterialLook>();
  /** Weight paint mode: the model shows its weights as a heat map (in place of its materials and volume colours). */
  heat = false;

  constructor(helpers: StyledHelpers) {
    this.helpers = helpers;
  }

  /** Styles `model` (if any) and the helpers; `lattice` feeds the evaluation points when they are shown. */
  apply(model: SceneModel | null, lattice: Lattice | null): void {
    const v = this.settings;
    if (model) {
      model.deformer.setVolumeColors(v.volumeColors, VOLUME_COLOR_RANGE);
      // `shown` is what the mesh draws: the material itself, or (GPU backend) its patched copy, which is
      // styled from the source material's own look
      const touch = (shown: THREE.Material, source: THREE.Material) => {
        const mat = shown as THREE.MeshStandardMaterial;
        const own = this.ownLook(source);
        if ('wireframe' in mat) mat.wireframe = own.wireframe || v.wireframe;
        const transparent = own.transparent || v.opacity < 1;
        if (mat.transparent !== transparent) mat.needsUpdate = true;
        mat.opacity = own.opacity * v.opacity;
        mat.transparent = transparent;
        mat.depthWrite = v.opacity < 1 ? false : own.depthWrite;
      };
      touch(this.volumeMaterial, this.volumeMaterial);
      touch(this.heatMaterial, this.heatMaterial);
      for (const [mesh, original] of model.materials) {
        const sources = Array.isArray(original) ? original : [original];
        for (const m of sources) touch(m, m);
        const source = this.heat ? this.heatMaterial : v.volumeColors ? this.volumeMaterial : original;
        const shown = model.deformer.materialFor(mesh, source);
        if (shown !== source) {
          const from = Array.isArray(source) ? source : [source];
          (Array.isArray(shown) ? shown : [shown]).forEach((m, i) => touch(m, from[i]!));
        }
        mesh.material = shown;
      }
    }
    const { lattice: lh, evalPoints: eh } = this.helpers;
    lh.showGhost = v.restGhost;
    lh.lines.visible = v.latticeLines;
    lh.pointSize = v.pointSize;
    if (eh.spans[0] !== v.evalSpans) eh.spans = v.evalSpans;
    eh.visible = v.evalPoints;
    if (v.evalPoints && lattice) eh.update(lattice);
  }

  /**
   * Puts every model material back to its own look (for exports; `apply` re-applies the view). On the GPU
   * backend the mesh keeps drawing the patched copy (given the own look too), so a frame drawn meanwhile
   * still shows the deformed shape; the deformer hands the exporters the sources.
   */
  restoreOwnLooks(model: SceneModel): void {
    const restore = (shown: THREE.Material, source: THREE.Material) => {
      const mat = shown as THREE.MeshStandardMaterial;
      const own = this.ownLook(source);
      if (mat.transparent !== own.transparent) mat.needsUpdate = true;
      mat.opacity = own.opacity; mat.transparent = own.transparent; mat.depthWrite = own.depthWrite;
      if ('wireframe' in mat) mat.wireframe = own.wireframe;
    };
    for (const [mesh, original] of model.materials) {
      const sources = Array.isArray(original) ? original : [original];
      for (const m of sources) restore(m, m);
      const shown = model.deformer.materialFor(mesh, original);
      if (shown !== original) (Array.isArray(shown) ? shown : [shown]).forEach((m, i) => restore(m, sources[i]!));
      mesh.material = shown;
    }
  }

  dispose(): void {
    this.volumeMaterial.dispose();
    this.heatMaterial.dispose();
  }

  /** A material's own opacity/transparency/wireframe, as it came with the model (exports read it). */
  ownLook(mat: THREE.Material & { wireframe?: boolean }): MaterialLook {
    let look = this.looks.get(mat);
    if (!look) {
      look = { opacity: mat.opacity, transparent: mat.transparent, depthWrite: mat.depthWrite, wireframe: mat.wireframe ?? false };
      this.looks.set(mat, look);
    }
    return look;
  }
}
