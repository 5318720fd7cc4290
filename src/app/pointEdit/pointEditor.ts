import type { Lattice, Vec3 } from '../../core/index.js';
import { centroid, gatherPoints, moveControlPoints, setPoints, transformPoints, type Axis } from '../latticeEdits.js';

/** What point editing needs from the editor. */
export interface PointEditHost {
  /** The live lattice the edits mutate. */
  lattice(): Lattice;
  /** The mirror plane's axis while mirror editing is on, else null. */
  mirrorAxis(): Axis | null;
  /** These control points moved: the deformer is told them (on the next frame). */
  moved(indices: readonly number[]): void;
  /** The edit is complete: deform what is pending now and record one undo step. Returns the core ms. */
  finish(label: string): number;
}

/**
 * Moving control points: a drag (pointer or gizmo) is begin -> preview(matrix)* -> end, each preview
 * setting the points to their start positions transformed by the matrix since the drag began (mirrored
 * if asked); `move` and `moveCentroidTo` are the one-step edits (numeric entry, the test hook). Every
 * path reports exactly the points it wrote, so the deformer never has to diff the lattice.
 */
export class PointEditor {
  private readonly host: PointEditHost;
  private indices: number[] = [];
  private start: Float64Array = new Float64Array(0);
  private dragging = false;

  constructor(host: PointEditHost) {
    this.host = host;
  }

  /** True between begin and end: undo waits for the release. */
  get active(): boolean {
    return this.dragging;
  }

  begin(indices: readonly number[]): void {
    this.indices = [...indices];
    this.start = gatherPoints(this.host.lattice(), this.indices);
    this.dragging = true;
  }

  /** `matrix` (column-major 4x4) maps the points' positions at begin to where they are now. */
  preview(matrix: ArrayLike<number>): void {
    if (!this.dragging) return;
    this.host.moved(transformPoints(this.host.lattice(), this.indices, this.start, matrix, this.host.mirrorAxis()));
  }

  /**
   * Sets the points given to begin to `positions` (flat xyz, in begin's order), mirrored if asked: for
   * tools whose points do not move by one matrix (a surface drag solving for control points, proportional
   * falloff).
   */
  previewPoints(positions: ArrayLike<number>): void {
    if (!this.dragging) return;
    if (positions.length !== this.start.length) {
      throw new RangeError(`previewPoints: ${positions.length / 3} positions for ${this.indices.length} points`);
    }
    this.host.moved(setPoints(this.host.lattice(), this.indices, positions, this.host.mirrorAxis()));
  }

  end(label: string): void {
    if (!this.dragging) return;
    this.dragging = false;
    this.host.finish(label);
  }

  /** Moves `indices` by `delta` as one undo step (mirrored if asked); returns the core ms. */
  move(indices: readonly number[], delta: Vec3, label = 'Move points'): number {
    this.host.moved(moveControlPoints(this.host.lattice(), indices, delta, this.host.mirrorAxis()));
    return this.host.finish(label);
  }

  /** Numeric entry: moves `indices` so their centroid lands at `target` (nothing when it is there). */
  moveCentroidTo(indices: readonly number[], target: Vec3): void {
    const c = centroid(this.host.lattice(), indices);
    if (!c) return;
    const d: Vec3 = [target[0] - c[0], target[1] - c[1], target[2] - c[2]];
    if (d.every((x) => x === 0)) return;
    this.move(indices, d, 'Move selection (numeric)');
  }
}
