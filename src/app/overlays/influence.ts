import * as THREE from 'three';
import { AxisBasis, localCoordinates, type Lattice } from '../../core/index.js';

/** Vertices looked at when showing a point's influence (bigger models are sampled evenly). */
export const INFLUENCE_MAX_VERTICES = 120_000;
/** Weights below this fraction of the hovered point's largest weight are not drawn. */
const MIN_FRACTION = 0.02;

/**
 * Control point `index`'s weight B_i(s)·B_j(t)·B_k(u) at each of the points whose lattice coordinates are
 * `local` (3 per point), written into `out` (one per point). The deformation moves point v by
 * Σ_index out[v]·(P_index − P⁰_index), so this is exactly how much of a drag of that point v follows.
 */
export function pointWeights(out: Float32Array, lattice: Lattice, index: number, local: ArrayLike<number>): Float32Array {
  const target = lattice.ijk(index); // flat index (i·ny + j)·nz + k
  const axes = [0, 1, 2].map((a) => new AxisBasis(lattice.basis[a]!, lattice.counts[a]!));
  const m = Math.max(...axes.map((a) => a.m));
  const idx = new Int32Array(m);
  const w = new Float64Array(m);
  for (let v = 0; v < out.length; v++) {
    let product = 1;
    for (let a = 0; a < 3 && product !== 0; a++) {
      const basis = axes[a]!;
      basis.eval(local[3 * v + a]!, idx, w, null);
      let wa = 0;
      for (let e = 0; e < basis.m; e++) if (idx[e] === target[a]) wa += w[e]!;
      product *= wa;
    }
    out[v] = product;
  }
  return out;
}

/** What the overlay reads from the bound model. */
export interface InfluenceSource {
  /** Rest positions in root space (the binding's input). */
  rest(): Float32Array | null;
  /** Deformed positions in root space (where the dots are drawn). */
  deformed(): Float32Array | null;
}

/**
 * Hovering a control point shows which vertices it moves: a dot on each vertex it influences, coloured by
 * its weight there (dim blue = little, bright yellow = most). The weight is that one point's basis product
 * B_i(s)·B_j(t)·B_k(u) at the vertex's lattice coordinates, computed on hover from local coordinates that
 * are cached per model and lattice frame, so a Bernstein lattice visibly pulls the whole model a little and
 * a B-spline point only its neighbourhood.
 */
export class InfluenceOverlay extends THREE.Points {
  private readonly source: InfluenceSource;
  private local: Float64Array | null = null;
  private localKey = '';
  private stride = 1;

  constructor(source: InfluenceSource) {
    super(new THREE.BufferGeometry(), new THREE.PointsMaterial({
      size: 4, sizeAttenuation: false, vertexColors: true, depthTest: false, transparent: true, opacity: 0.9,
    }));
    this.source = source;
    this.name = 'influence';
    this.visible = false;
    this.frustumCulled = false;
    this.renderOrder = 998;
  }

  /** Shows point `index`'s influence over the model (or hides the overlay for -1). Returns the dots drawn. */
  show(lattice: Lattice | null, index: number): number {
    const deformed = index >= 0 && lattice ? this.source.deformed() : null;
    const local = deformed && lattice ? this.localCoordinates(lattice) : null;
    if (!lattice || !deformed || !local || index >= lattice.count) {
      this.visible = false;
      return 0;
    }
    const weights = pointWeights(new Float32Array(local.length / 3), lattice, index, local);
    let max = 0;
    for (let v = 0; v < weights.length; v++) if (weights[v]! > max) max = weights[v]!;
    const count = weights.length;
    if (max <= 0) {
      this.visible = false;
      return 0;
    }
    const positions: number[] = [];
    const colors: number[] = [];
    const c = new THREE.Color();
    const low = new THREE.Color(0x2050ff), high = new THREE.Color(0xffff40);
    for (let v = 0; v < count; v++) {
      const f = weights[v]! / max;
      if (f < MIN_FRACTION) continue;
      const q = 3 * v * this.stride;
      positions.push(deformed[q]!, deformed[q + 1]!, deformed[q + 2]!);
      c.copy(low).lerp(high, Math.sqrt(f));
      colors.push(c.r, c.g, c.b);
    }
    this.geometry.dispose();
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    this.geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
    this.visible = true;
    return positions.length / 3;
  }

  hide(): void {
    this.visible = false;
  }

  /** Local coordinates of (a sample of) the rest vertices in `lattice`'s frame, cached per model + frame. */
  private localCoordinates(lattice: Lattice): Float64Array | null {
    const rest = this.source.rest();
    if (!rest) return null;
    const f = lattice.frame;
    const key = `${rest.length}|${rest[0]}|${rest[rest.length - 1]}|${f.origin.join(',')}|${f.axes.flat().join(',')}`;
    if (this.local && key === this.localKey) return this.local;
    const vertices = rest.length / 3;
    this.stride = Math.max(1, Math.ceil(vertices / INFLUENCE_MAX_VERTICES));
    const sample = this.stride === 1 ? rest : Float32Array.from({ length: 3 * Math.floor(vertices / this.stride) }, (_, k) => rest[3 * this.stride * Math.floor(k / 3) + (k % 3)]!);
    this.local = localCoordinates(new Float64Array(sample.length), f, sample);
    this.localKey = key;
    return this.local;
  }

  override dispose(): void {
    this.geometry.dispose();
    (this.material as THREE.Material).dispose();
  }
}
