import { fitLattice, parseLatticeFile, type BasisKind, type LatticeShapeKind, type Lattice, type OutsideFalloff, type OutsideMode, type Vec3 } from '../../core/index.js';
import { errorText } from '../shared/errorText.js';
import { shapeChange } from '../shared/shapeChange.js';
import { changeBasis, changeOutside, changeResolution, resetLattice, type Axis } from '../shared/latticeEdits.js';
import { EDITOR_MAX_COUNT, type FitSettings } from '../document/document.js';
import type { EditorEventHub } from '../events/editorEvents.js';

/** Above this many vertices, rebinding shows "working" text and yields a frame first. */
export const BIG_MESH_VERTICES = 200_000;

/** What lattice structure edits need from the editor. */
export interface StructureHost {
  lattice(): Lattice;
  /** Vertices of the model; 0 with no model. */
  vertexCount(): number;
  /** The model's rest positions in root space (for re-fitting), or null with no model. */
  restPositions(): Float32Array | null;
  fit(): FitSettings;
  setFit(fit: FitSettings): void;
  /** Rebinds the model to a lattice of another structure and records `label` as one undo step. */
  replace(lattice: Lattice, label: string): void;
  /** Serializes the job with the editor's other async work. */
  run(job: () => Promise<void>): Promise<void>;
  working(text: string, job: () => void): Promise<void>;
  /** Fits the view to the lattice without moving the camera. */
  frame(): void;
}

/**
 * Edits that change the lattice's structure (resolution, bases, outside mode, reset, re-fit, a loaded
 * file): each makes a new lattice from the one live when its job runs, rebinds and is one undo step.
 */
export class StructureEdits {
  private readonly host: StructureHost;
  private readonly events: EditorEventHub;

  constructor(host: StructureHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
  }

  setCounts(counts: Vec3): void {
    const c = this.host.lattice().counts;
    if (c[0] === counts[0] && c[1] === counts[1] && c[2] === counts[2]) return;
    void this.replace('Resolution', () => changeResolution(this.host.lattice(), counts));
  }

  setBasis(axis: Axis | 'all', basis: BasisKind): void {
    void this.replace('Basis', () => changeBasis(this.host.lattice(), basis, axis));
  }

  setOutside(outside: OutsideMode): void {
    if (this.host.lattice().outside === outside) return;
    void this.replace('Outside mode', () => changeOutside(this.host.lattice(), outside));
  }

  /** The falloff outside mode's distance or curve (only while the lattice is in that mode). */
  setFalloff(changes: Partial<OutsideFalloff>): void {
    const f = this.host.lattice().falloff;
    if (!f || ((changes.distance ?? f.distance) === f.distance && (changes.curve ?? f.curve) === f.curve)) return;
    void this.replace('Outside falloff', () => {
      const l = this.host.lattice();
      return l.with({ falloff: { ...l.falloff!, ...changes } });
    });
  }

  reset(): void {
    void this.replace('Reset lattice', () => resetLattice(this.host.lattice()));
  }

  /** New rest lattice fitted to the (rest) model, or the objects selected in the outliner; keeps shape, counts, bases and outside mode; deformation cleared. */
  refit(fit: Partial<FitSettings> = {}): Promise<void> {
    if (this.host.vertexCount() === 0) return Promise.resolve(); // no model
    this.host.setFit({ ...this.host.fit(), ...fit });
    return this.replace('Re-fit', () => this.fitted(this.host.lattice().shape.kind));
  }

  /** Re-fits the lattice around the model as a box, cylinder or sphere (Re-fit with another shape); one undo step. */
  setShape(kind: LatticeShapeKind): Promise<void> {
    if (this.host.vertexCount() === 0 || this.host.lattice().shape.kind === kind) return Promise.resolve();
    return this.replace('Lattice shape', () => this.fitted(kind));
  }

  /** A new rest lattice fitted to the selected objects (none: the scene), shaped as the live one; null without a model. */
  fitNew(): Lattice | null {
    return this.host.vertexCount() === 0 ? null : this.fitted(this.host.lattice().shape.kind);
  }

  /** A rest lattice of `kind` fitted to the rest model, with the live lattice's counts, bases and outside mode where the shape allows. */
  private fitted(kind: LatticeShapeKind): Lattice {
    // read when the job runs: a queued subdivision or a later padding change comes first
    const l = this.host.lattice();
    const settings = this.host.fit();
    const { counts, basis } = shapeChange(l, kind);
    return fitLattice(this.host.restPositions()!, {
      shape: kind, counts, basis, outside: l.outside, ...(l.falloff ? { falloff: { ...l.falloff } } : {}), padding: settings.padding, oriented: settings.oriented,
    });
  }

  /** Loads a lattice file (.prm by its name, else JSON); errors name the file and leave the current lattice untouched. */
  loadText(fileName: string, text: string): void {
    let next: Lattice;
    try {
      next = parseLatticeFile(fileName, text);
      // the file format allows 64 per axis (the CLI takes them); the editor's panel, picking and
      // undo snapshots are sized for 16
      const big = next.counts.findIndex((n) => n > EDITOR_MAX_COUNT);
      if (big >= 0) {
        throw new Error(`${fileName}: counts[${big}] is ${next.counts[big]}; the editor edits up to ${EDITOR_MAX_COUNT} control points per axis (ffd deform takes up to 64)`);
      }
    } catch (error) {
      const m = errorText(error);
      this.events.emit('error', m.includes(fileName) ? m : `${fileName}: ${m}`);
      return;
    }
    void this.replace('Load lattice', () => next, () => {
      this.host.frame();
      this.events.emit('status', `Loaded lattice from ${fileName}`);
    });
  }

  /**
   * Replaces the lattice by `make()` (evaluated when the job runs, against the lattice of that moment),
   * rebinds and commits one undo step. Big meshes get "working" feedback and a painted frame first.
   */
  private replace(label: string, make: () => Lattice, after?: () => void): Promise<void> {
    return this.host.run(async () => {
      const vertices = this.host.vertexCount();
      const apply = () => {
        this.host.replace(make(), label);
        after?.();
      };
      try {
        if (vertices > BIG_MESH_VERTICES) await this.host.working(`${label}: rebinding ${vertices.toLocaleString('en-US')} vertices…`, apply);
        else apply();
      } catch (error) {
        this.events.emit('error', `${label} failed: ${errorText(error)}`);
        this.events.emit('changed');
      }
    });
  }
}
