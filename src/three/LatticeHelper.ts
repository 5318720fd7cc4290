import * as THREE from 'three';
import { isPeriodic, type Lattice } from '../core/index.js';
import { createDiscTexture } from './pointSprite.js';

export interface LatticeHelperColors {
  point: THREE.ColorRepresentation;
  hover: THREE.ColorRepresentation;
  selected: THREE.ColorRepresentation;
  line: THREE.ColorRepresentation;
  ghost: THREE.ColorRepresentation;
  /** Points with a locked axis (and, mixed with `selected`, selected locked points). */
  locked: THREE.ColorRepresentation;
}

const DEFAULT_COLORS: LatticeHelperColors = {
  point: 0xeeeeee,
  hover: 0x33ddff,
  selected: 0xff8c1a,
  line: 0xa8c0e0,
  ghost: 0x7a8899,
  locked: 0xa070ff,
};

/**
 * Index pairs of the lattice edges (i, j, k neighbours), flat index (i*ny + j)*nz + k. With `wrapJ` (a
 * cylinder's full turn, a sphere) the j axis is a ring: its last point joins its first, so a shaped
 * lattice draws as rings (j), spokes (i) and vertical lines or meridians (k).
 */
export function latticeEdges(counts: readonly [number, number, number], wrapJ = false): Uint32Array {
  const [nx, ny, nz] = counts;
  const edges: number[] = [];
  const idx = (i: number, j: number, k: number) => (i * ny + j) * nz + k;
  // two points around would draw one segment twice
  const wrap = wrapJ && ny > 2;
  for (let i = 0; i < nx; i++)
    for (let j = 0; j < ny; j++)
      for (let k = 0; k < nz; k++) {
        if (i + 1 < nx) edges.push(idx(i, j, k), idx(i + 1, j, k));
        if (j + 1 < ny) edges.push(idx(i, j, k), idx(i, j + 1, k));
        else if (wrap) edges.push(idx(i, j, k), idx(i, 0, k));
        if (k + 1 < nz) edges.push(idx(i, j, k), idx(i, j, k + 1));
      }
  return new Uint32Array(edges);
}

/**
 * Draws a lattice: deformed lattice lines, control points (with hover and selection colours) and an
 * optional ghost of the rest lattice. Points and lines draw on top of the model (no depth test, drawn last)
 * so points inside the model stay visible and pickable.
 */
export class LatticeHelper extends THREE.Group {
  readonly points: THREE.Points;
  readonly lines: THREE.LineSegments;
  readonly ghost: THREE.LineSegments;
  private readonly colors: { [K in keyof LatticeHelperColors]: THREE.Color };
  private readonly disc: THREE.DataTexture;
  private counts: [number, number, number] = [0, 0, 0];
  /** The shape kind (and whether j wraps) the buffers were built for: edges and rest grid differ at equal counts. */
  private shapeKind = '';
  private selected = new Set<number>();
  private hover = -1;
  private locks: Uint8Array | null = null;
  private readonly lockedSelected: THREE.Color;
  /** The frame (origin, then the axes) the ghost was written for: it is the rest grid's only input. */
  private readonly ghostFrame = new Float64Array(12).fill(NaN);

  constructor(colors: Partial<LatticeHelperColors> = {}, pointSize = 11) {
    super();
    this.name = 'LatticeHelper';
    const c = { ...DEFAULT_COLORS, ...colors };
    this.colors = {
      point: new THREE.Color(c.point), hover: new THREE.Color(c.hover), selected: new THREE.Color(c.selected),
      line: new THREE.Color(c.line), ghost: new THREE.Color(c.ghost), locked: new THREE.Color(c.locked),
    };
    this.lockedSelected = this.colors.selected.clone().lerp(this.colors.locked, 0.6);
    this.disc = createDiscTexture();
    const pointMaterial = new THREE.PointsMaterial({
      size: pointSize, sizeAttenuation: false, vertexColors: true, map: this.disc,
      alphaTest: 0.5, transparent: true, depthTest: false, depthWrite: false,
    });
    const lineMaterial = new THREE.LineBasicMaterial({
      color: this.colors.line, transparent: true, opacity: 0.85, depthTest: false, depthWrite: false,
    });
    const ghostMaterial = new THREE.LineBasicMaterial({
      color: this.colors.ghost, transparent: true, opacity: 0.45, depthWrite: false,
    });
    this.points = new THREE.Points(new THREE.BufferGeometry(), pointMaterial);
    this.lines = new THREE.LineSegments(new THREE.BufferGeometry(), lineMaterial);
    this.ghost = new THREE.LineSegments(new THREE.BufferGeometry(), ghostMaterial);
    this.points.renderOrder = 1002;
    this.lines.renderOrder = 1001;
    this.ghost.renderOrder = 1000;
    for (const o of [this.points, this.lines, this.ghost]) o.frustumCulled = false;
    this.ghost.visible = false;
    this.add(this.ghost, this.lines, this.points);
  }

  /** A thin translucent copy (onion skin): lines only, at `opacity`, drawn under the live lattice. */
  ghostStyle(opacity: number): void {
    this.points.visible = false;
    const lines = this.lines.material as THREE.LineBasicMaterial;
    lines.opacity = opacity;
    this.lines.renderOrder = 999;
  }

  set pointSize(px: number) {
    (this.points.material as THREE.PointsMaterial).size = px;
  }

  set showGhost(on: boolean) {
    this.ghost.visible = on;
  }

  get showGhost(): boolean {
    return this.ghost.visible;
  }

  /** Rebuilds buffers for the lattice's counts if needed, then copies points and the rest grid. */
  update(lattice: Lattice): void {
    const [nx, ny, nz] = lattice.counts;
    const n = lattice.count;
    const shapeKind = `${lattice.shape.kind}${isPeriodic(lattice.shape) ? ':ring' : ''}`;
    if (nx !== this.counts[0] || ny !== this.counts[1] || nz !== this.counts[2] || shapeKind !== this.shapeKind) {
      this.counts = [nx, ny, nz];
      this.shapeKind = shapeKind;
      const pos = new THREE.BufferAttribute(new Float32Array(3 * n), 3);
      const col = new THREE.BufferAttribute(new Float32Array(3 * n), 3);
      const edges = new THREE.BufferAttribute(latticeEdges(this.counts, isPeriodic(lattice.shape)), 1);
      this.points.geometry.dispose();
      this.lines.geometry.dispose();
      this.ghost.geometry.dispose();
      const pg = new THREE.BufferGeometry();
      pg.setAttribute('position', pos);
      pg.setAttribute('color', col);
      const lg = new THREE.BufferGeometry();
      lg.setAttribute('position', pos);
      lg.setIndex(edges);
      const gg = new THREE.BufferGeometry();
      gg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
      gg.setIndex(edges);
      this.points.geometry = pg;
      this.lines.geometry = lg;
      this.ghost.geometry = gg;
      this.selected = new Set([...this.selected].filter((i) => i < n));
      if (this.hover >= n) this.hover = -1;
      this.ghostFrame.fill(NaN);
      this.writeColors();
    }
    const pos = this.points.geometry.getAttribute('position') as THREE.BufferAttribute;
    (pos.array as Float32Array).set(lattice.points);
    pos.needsUpdate = true;
    // a drag moves points, not the rest grid: rewrite the ghost only when the frame changed
    if (!this.frameChanged(lattice)) return;
    const ghostPos = this.ghost.geometry.getAttribute('position') as THREE.BufferAttribute;
    const g = ghostPos.array as Float32Array;
    for (let i = 0; i < n; i++) {
      const p = lattice.restPoint(i);
      g[3 * i] = p[0];
      g[3 * i + 1] = p[1];
      g[3 * i + 2] = p[2];
    }
    ghostPos.needsUpdate = true;
  }

  /** Whether `lattice`'s frame differs from the one the ghost shows (and remembers it). */
  private frameChanged(lattice: Lattice): boolean {
    const { origin, axes } = lattice.frame;
    const f = this.ghostFrame;
    let changed = false;
    for (let c = 0; c < 3; c++) {
      if (f[c] !== origin[c]) { f[c] = origin[c]; changed = true; }
      for (let a = 0; a < 3; a++) {
        if (f[3 + 3 * a + c] !== axes[a][c]) { f[3 + 3 * a + c] = axes[a][c]; changed = true; }
      }
    }
    return changed;
  }

  /** Sets which points show as selected and which one as hovered (-1 for none). */
  setHighlight(selected: Iterable<number>, hover = -1): void {
    this.selected = new Set(selected);
    this.hover = hover;
    this.writeColors();
  }

  /** Per-point axis locks (non-zero: some axis locked): such points draw violet (pink when selected). */
  setLocks(locks: Uint8Array | null): void {
    this.locks = locks;
    this.writeColors();
  }

  private writeColors(): void {
    const col = this.points.geometry.getAttribute('color') as THREE.BufferAttribute | undefined;
    if (!col) return;
    const arr = col.array as Float32Array;
    const n = col.count;
    for (let i = 0; i < n; i++) {
      const locked = !!this.locks?.[i];
      const c = i === this.hover ? this.colors.hover
        : this.selected.has(i) ? (locked ? this.lockedSelected : this.colors.selected)
          : locked ? this.colors.locked : this.colors.point;
      arr[3 * i] = c.r;
      arr[3 * i + 1] = c.g;
      arr[3 * i + 2] = c.b;
    }
    col.needsUpdate = true;
  }

  override dispose(): void {
    for (const o of [this.points, this.lines, this.ghost]) {
      o.geometry.dispose();
      (o.material as THREE.Material).dispose();
    }
    this.disc.dispose();
  }
}
