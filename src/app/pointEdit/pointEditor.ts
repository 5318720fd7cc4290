import type { Lattice, Vec3 } from '../../core/index.js';
import { centroid, maxChange, setPoints, transformWeighted, type Axis } from '../shared/latticeEdits.js';

/** What point editing needs from the editor. */
export interface PointEditHost {
  /** The live lattice the edits mutate. */
  lattice(): Lattice;
  /** The mirror plane's axis while mirror editing is on, else null. */
  mirrorAxis(): Axis | null;
  /** Per-point axis locks (pointEdit/locks.ts bits), or null/absent for none. */
  locks?(): Uint8Array | null;
  /** These control points moved: the deformer is told them (on the next frame). */
  moved(indices: readonly number[]): void;
  /**
   * The edit is complete: deform what is pending now and record one undo step. `changed`: some point is
   * not where it was at begin (false for a cancel or a no-op). Returns the core ms.
   */
  finish(label: string, changed: boolean): number;
}

export interface BeginOptions {
  /** Proportional editing: a weight per lattice point (falloff.ts); points with weight > 0 move too. */
  weights?: Float64Array | null;
}

/** A change smaller than this times the lattice size is float noise (a gizmo click), not an edit. */
const NOOP_RELATIVE = 1e-7;

/**
 * Moving control points: a drag (pointer, gizmo, modal transform) is begin -> preview(matrix)* -> end (or
 * cancel), each preview setting the points to their start positions transformed by the matrix since the
 * drag began (weighted for proportional editing, mirrored if asked, locked axes kept); `move` and
 * `moveCentroidTo` are the one-step edits (numeric entry, the test hook). Every path reports exactly the
 * points it wrote, so the deformer never has to diff the lattice. A drag that changed nothing (beyond
 * float noise) puts the exact start back and records no undo step.
 */
export class PointEditor {
  private readonly host: PointEditHost;
  private indices: number[] = [];
  /** The points given to begin plus the proportional neighbours. */
  private affected: number[] = [];
  private weights: Float64Array | null = null;
  /** All lattice points at begin (locks and cancel restore from here). */
  private start: Float64Array = new Float64Array(0);
  private written = new Uint8Array(0);
  private dragging = false;

  constructor(host: PointEditHost) {
    this.host = host;
  }

  /** True between begin and end: undo waits for the release. */
  get active(): boolean {
    return this.dragging;
  }

  /** The points the current drag moves (selection plus proportional neighbours). */
  get moving(): readonly number[] {
    return this.affected;
  }

  begin(indices: readonly number[], options: BeginOptions = {}): void {
    const lattice = this.host.lattice();
    this.indices = [...indices];
    this.start = Float64Array.from(lattice.points);
    this.written = new Uint8Array(lattice.count);
    this.dragging = true;
    this.setWeights(options.weights ?? null);
  }

  /**
   * `matrix` (column-major 4x4) maps the points' positions at begin to where they are now. With
   * `individualPivot` (the pivot the matrix is built about) each point is transformed about itself.
   * `atWeight(w)` gives the transform at proportional strength w (modal rotate/scale: the angle or
   * factor scaled, as Blender); without it neighbours blend start and fully transformed position.
   */
  preview(matrix: ArrayLike<number>, individualPivot: Vec3 | null = null, atWeight: ((w: number) => ArrayLike<number>) | null = null): void {
    if (!this.dragging) return;
    const written = transformWeighted(this.host.lattice(), this.affected, this.start, matrix,
      { weights: this.weights, individualPivot, mirrorAxis: this.host.mirrorAxis(), atWeight });
    this.report(written);
  }

  /**
   * Sets the points given to begin to `positions` (flat xyz, in begin's order), mirrored if asked: for
   * tools whose points do not move by one matrix (a surface drag solving for control points).
   */
  previewPoints(positions: ArrayLike<number>): void {
    if (!this.dragging) return;
    if (positions.length !== 3 * this.indices.length) {
      throw new RangeError(`previewPoints: ${positions.length / 3} positions for ${this.indices.length} points`);
    }
    this.report(setPoints(this.host.lattice(), this.indices, positions, this.host.mirrorAxis()));
  }

  /**
   * Proportional radius or shape changed mid-drag: what the old weights moved goes back to its start, and
   * the next preview moves the points the new weights name.
   */
  setWeights(weights: Float64Array | null): void {
    if (!this.dragging) return;
    this.restore(this.touched());
    this.written.fill(0);
    this.weights = weights;
    this.affected = this.indices;
    if (weights) {
      const chosen = new Set(this.indices);
      this.affected = [...this.indices];
      for (let j = 0; j < weights.length; j++) if (weights[j]! > 0 && !chosen.has(j)) this.affected.push(j);
    }
  }

  /** Completes the drag as one undo step named `label` (none when nothing really changed). */
  end(label: string): void {
    if (!this.dragging) return;
    this.dragging = false;
    const lattice = this.host.lattice();
    const touched = this.touched();
    const size = Math.max(...lattice.frame.axes.map((a) => Math.hypot(a[0], a[1], a[2])));
    const noop = maxChange(lattice, touched, this.start) <= NOOP_RELATIVE * size;
    if (noop) this.restore(touched);
    this.host.finish(label, !noop);
  }

  /** Abandons the drag: every point it wrote gets its exact start position back; no undo step. */
  cancel(): void {
    if (!this.dragging) return;
    this.dragging = false;
    this.restore(this.touched());
    this.host.finish('Cancel', false);
  }

  /** Moves `indices` by `delta` as one undo step (mirrored if asked, locks kept); returns the core ms. */
  move(indices: readonly number[], delta: Vec3, label = 'Move points'): number {
    this.begin(indices);
    this.dragging = false;
    const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, delta[0], delta[1], delta[2], 1];
    this.report(transformWeighted(this.host.lattice(), indices, this.start, m, { mirrorAxis: this.host.mirrorAxis() }));
    return this.host.finish(label, maxChange(this.host.lattice(), this.touched(), this.start) > 0);
  }

  /** Numeric entry: moves `indices` so their centroid lands at `target` (nothing when it is there). */
  moveCentroidTo(indices: readonly number[], target: Vec3): void {
    const c = centroid(this.host.lattice(), indices);
    if (!c) return;
    const d: Vec3 = [target[0] - c[0], target[1] - c[1], target[2] - c[2]];
    if (d.every((x) => x === 0)) return;
    this.move(indices, d, 'Move selection (numeric)');
  }

  /** Puts locked coordinates back, remembers what was written, tells the host. */
  private report(written: number[]): void {
    const locks = this.host.locks?.() ?? null;
    const lattice = this.host.lattice();
    for (const i of written) {
      this.written[i] = 1;
      const l = locks ? locks[i]! : 0;
      if (!l) continue;
      const p = lattice.getPoint(i);
      for (let c = 0; c < 3; c++) if (l & (1 << c)) p[c] = this.start[3 * i + c]!;
      lattice.setPoint(i, p);
    }
    this.host.moved(written);
  }

  private touched(): number[] {
    const out: number[] = [];
    for (let i = 0; i < this.written.length; i++) if (this.written[i]) out.push(i);
    return out;
  }

  private restore(indices: readonly number[]): void {
    if (indices.length === 0) return;
    const lattice = this.host.lattice();
    for (const i of indices) lattice.setPoint(i, [this.start[3 * i]!, this.start[3 * i + 1]!, this.start[3 * i + 2]!]);
    this.host.moved(indices);
  }
}
