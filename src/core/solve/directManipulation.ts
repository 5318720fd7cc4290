import { FfdError } from '../errors.js';
import type { Lattice } from '../lattice.js';
import type { Vec3 } from '../types.js';
import { ConstraintRows } from './constraintRows.js';
import { ConstraintSystem } from './constraintSystem.js';
import { resolveFreeSet, type FreeSetSpec } from './freeSet.js';

/** A point of the model in rest space, dragged (it gets a target each step) or pinned where it is now. */
export interface DragConstraint {
  point: Vec3 | ArrayLike<number>;
  pinned?: boolean;
  /**
   * For a pinned point: where it must be, world space. Default: where the lattice puts it at the start.
   * (After an edit that moved a pin, a session over the other control points with the pins' old
   * positions as targets puts them back.)
   */
  target?: Vec3 | ArrayLike<number>;
  /** Relative importance when not every constraint can be met (more constraints than free points, damping). Default 1. */
  weight?: number;
}

export interface DirectManipulationOptions {
  /** Which control points may move; default all. Cells and falloff are measured around the dragged points. */
  free?: FreeSetSpec;
  /** Tikhonov damping λ ≥ 0 (min ‖BΔP − ΔX‖² + λ‖ΔP‖²); default 0, the exact minimum-norm answer. */
  damping?: number;
}

export interface SolveResult {
  /** Control points the solve may change (the same every step of a session), ascending. */
  readonly changed: Int32Array;
  /** Largest and root-mean-square distance between a constrained point and its target, world units. */
  readonly residualMax: number;
  readonly residualRms: number;
  /** Rank of the system: below the constraint count when constraints are dependent or too many. */
  readonly rank: number;
}

/**
 * One drag of surface points (Hsu, Hughes & Kaufman 1992). Created at drag start: it records the
 * lattice's control points and the constrained points' current positions, builds the rows of B and
 * factorises the system once. Each `solve(targets)` then costs a back-substitution and Bᵀz: the
 * lattice is set to start + ΔP with ΔP the minimum-norm change of the free control points that moves
 * every dragged point to its target and keeps every pinned point where it was at the start.
 */
export class DirectManipulation {
  readonly lattice: Lattice;
  readonly system: ConstraintSystem;
  readonly constraintCount: number;
  /** Indices of the dragged (not pinned) constraints, in order: targets come in this order. */
  readonly dragged: Int32Array;
  /** Deformed position of every constraint at the start, 3m. */
  readonly startPositions: Float64Array;
  /** Where each pinned constraint must be, 3m (the start position unless the constraint named a target). */
  private readonly pinTargets: Float64Array;
  private readonly startPoints: Float64Array;
  private readonly next: Float64Array;
  private readonly deltaX: Float64Array;
  private readonly deltaP: Float64Array;
  private readonly changed: Int32Array;
  private readonly check: Float64Array;

  constructor(lattice: Lattice, constraints: readonly DragConstraint[], options: DirectManipulationOptions = {}) {
    const m = constraints.length;
    const points = new Float64Array(3 * m), weights = new Float64Array(m), dragged: number[] = [];
    constraints.forEach((c, i) => {
      if (!c || !c.point || c.point.length !== 3) throw new FfdError(`constraint ${i}: point must be three numbers`);
      points.set([c.point[0], c.point[1], c.point[2]], 3 * i);
      weights[i] = c.weight ?? 1;
      if (!c.pinned) dragged.push(i);
    });
    this.lattice = lattice;
    this.constraintCount = m;
    this.dragged = Int32Array.from(dragged);
    const rows = new ConstraintRows(lattice, points);
    this.startPoints = Float64Array.from(lattice.points);
    const d = lattice.displacements();
    this.startPositions = new Float64Array(3 * m);
    for (let c = 0; c < m; c++) rows.position(c, d, this.startPositions);
    this.pinTargets = Float64Array.from(this.startPositions);
    constraints.forEach((c, i) => {
      if (!c.pinned || c.target === undefined) return;
      if (c.target.length !== 3 || ![0, 1, 2].every((a) => Number.isFinite(c.target![a]))) throw new FfdError(`constraint ${i}: target must be three finite numbers`);
      for (let a = 0; a < 3; a++) this.pinTargets[3 * i + a] = c.target[a];
    });
    const anchorLocal = new Float64Array(3 * dragged.length), anchorWorld = new Float64Array(3 * dragged.length);
    dragged.forEach((c, p) => {
      for (let a = 0; a < 3; a++) { anchorLocal[3 * p + a] = rows.local[3 * c + a]; anchorWorld[3 * p + a] = this.startPositions[3 * c + a]; }
    });
    const free = resolveFreeSet(lattice, options.free, { local: anchorLocal, world: anchorWorld });
    this.system = new ConstraintSystem(rows, free, weights, options.damping ?? 0);
    const active = this.system.active, members = free.members;
    if (members) {
      const all: number[] = [];
      for (let a = 0; a < active.length; a++) all.push(...members[active[a]]);
      this.changed = Int32Array.from(all);
    } else {
      this.changed = new Int32Array(active.length);
      for (let a = 0; a < active.length; a++) this.changed[a] = free.indices[active[a]];
    }
    this.changed.sort();
    this.next = new Float64Array(this.startPoints.length);
    this.deltaX = new Float64Array(3 * m);
    this.deltaP = new Float64Array(3 * active.length);
    this.check = new Float64Array(3 * m);
  }

  /** The deformed position of constraint c at the start. */
  startPosition(c: number): Vec3 {
    return [this.startPositions[3 * c], this.startPositions[3 * c + 1], this.startPositions[3 * c + 2]];
  }

  /**
   * Moves the dragged points to `targets` (3 numbers per dragged constraint, in `dragged` order)
   * from the drag's start state, pins held, and writes the lattice (one `setPoints`).
   */
  solve(targets: ArrayLike<number>): SolveResult {
    const nd = this.dragged.length;
    if (targets.length !== 3 * nd) throw new FfdError(`targets: expected ${3 * nd} numbers (3 per dragged point), got ${targets.length}`);
    const dx = this.deltaX, pins = this.pinTargets, start = this.startPositions;
    for (let i = 0; i < dx.length; i++) dx[i] = pins[i] - start[i];
    for (let p = 0; p < nd; p++) {
      const c = this.dragged[p];
      for (let a = 0; a < 3; a++) {
        const t = targets[3 * p + a];
        if (!Number.isFinite(t)) throw new FfdError(`targets: dragged point ${p} has a non-finite coordinate`);
        dx[3 * c + a] = t - this.startPositions[3 * c + a];
      }
    }
    const sys = this.system, active = sys.active, free = sys.free, dp = this.deltaP;
    sys.solve(dx, dp);
    const next = this.next;
    next.set(this.startPoints);
    const members = free.members;
    for (let a = 0; a < active.length; a++) {
      if (members) {
        // a tied group's members all take the unknown's change
        for (const q of members[active[a]]) { next[3 * q] += dp[3 * a]; next[3 * q + 1] += dp[3 * a + 1]; next[3 * q + 2] += dp[3 * a + 2]; }
        continue;
      }
      const q = free.indices[active[a]];
      next[3 * q] += dp[3 * a]; next[3 * q + 1] += dp[3 * a + 1]; next[3 * q + 2] += dp[3 * a + 2];
    }
    for (let i = 0; i < next.length; i++) if (!Number.isFinite(next[i])) this.refuseOverflow(targets);
    this.lattice.setPoints(next);
    return { changed: this.changed, ...this.residual(), rank: sys.rank };
  }

  /**
   * Finite targets whose control points float64 cannot hold (a target at 1e308 on a unit lattice):
   * names the constraint that asks for the largest move, the one that overflows first.
   */
  private refuseOverflow(targets: ArrayLike<number>): never {
    const dx = this.deltaX;
    let worst = 0, size = -1;
    for (let c = 0; c < this.constraintCount; c++) {
      const move = Math.max(Math.abs(dx[3 * c]), Math.abs(dx[3 * c + 1]), Math.abs(dx[3 * c + 2]));
      if (!(move <= size)) { worst = c; size = move; }
    }
    const p = this.dragged.indexOf(worst);
    const target = [0, 1, 2].map((a) => (p >= 0 ? targets[3 * p + a] : this.pinTargets[3 * worst + a]));
    throw new FfdError(`constraint ${worst}: the target (${target.join(', ')}) is too far from where the lattice puts the point: the control points that would move it there are beyond float64's range`);
  }

  /** Puts the lattice back as it was at the drag start. */
  cancel(): void {
    this.lattice.setPoints(this.startPoints);
  }

  /** Distances between what the solve achieves (B·ΔP from the cached system) and each constraint's move. */
  private residual(): { residualMax: number; residualRms: number } {
    const m = this.constraintCount, got = this.check, want = this.deltaX;
    this.system.achieved(this.deltaP, got);
    let max = 0, sum = 0;
    for (let c = 0; c < m; c++) {
      const e = Math.hypot(got[3 * c] - want[3 * c], got[3 * c + 1] - want[3 * c + 1], got[3 * c + 2] - want[3 * c + 2]);
      max = Math.max(max, e); sum += e * e;
    }
    return { residualMax: max, residualRms: m > 0 ? Math.sqrt(sum / m) : 0 };
  }
}
