import type * as THREE from 'three';
import type { Lattice } from '../../core/index.js';
import { EvaluationPointsHelper } from '../../three/EvaluationPointsHelper.js';
import { LatticeHelper } from '../../three/LatticeHelper.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import type { SceneModel } from '../model/sceneModel.js';
import { FalloffShell } from './falloffShell.js';
import { OtherLattices } from './otherLattices.js';
import { InfluenceOverlay } from './influence.js';
import type { StatsOverlay } from './stats.js';

/** What the lattice overlays read. */
export interface LatticeOverlaysHost {
  model(): SceneModel | null;
  /** The evaluation points are shown (a view setting). */
  evalPoints(): boolean;
  /** The control point under the pointer, or -1. */
  hover(): number;
  /** A point edit is running (the influence dots wait for its release). */
  editing(): boolean;
  /** The scene's lattices other than the active one (drawn faintly). */
  others?(): readonly Lattice[];
}

/**
 * What is drawn in lattice space over the model: the lattice (lines, points, highlight, locks, ghost),
 * the evaluation points and the influence dots of the hovered point. They follow every deform, and the
 * stats line takes the deform's time.
 */
export class LatticeOverlays {
  readonly lattice = new LatticeHelper();
  /** The evaluation points read their positions back every update: always the CPU backend. */
  readonly evalPoints = new EvaluationPointsHelper(16);
  /** Hovering a point shows the vertices it moves. */
  readonly influence: InfluenceOverlay;
  /** The outside falloff's reach, while its slider moves. */
  readonly shell = new FalloffShell();
  readonly others = new OtherLattices();

  constructor(scene: THREE.Object3D, private readonly host: LatticeOverlaysHost, private readonly stats: StatsOverlay, events: EditorEventHub) {
    this.evalPoints.visible = false;
    this.influence = new InfluenceOverlay({
      rest: () => host.model()?.deformer.restPositionsInRoot() ?? null,
      deformed: () => host.model()?.deformer.deformedPositionsInRoot() ?? null,
    });
    scene.add(this.lattice, this.evalPoints, this.influence, this.shell);
    this.lattice.add(this.others); // under the active one: the view style's lattice switch hides them too
    this.shell.onHidden = () => events.emit('renderRequested');
    events.on('deformed', ({ lattice, result }) => {
      if (result && result.changed !== 0) {
        // nothing moved shows ~0 ms; keep the last real update
        this.stats.lastUpdateMs = result.coreMs;
        this.stats.render();
      }
      this.follow(lattice);
      if (host.others) this.others.update(host.others());
      this.others.visible = this.lattice.lines.visible; // "lattice lines" off hides the other lattices' too
      events.emit('renderRequested');
    });
  }

  /** Highlights the selection and the hovered point; the influence dots show the hovered one's reach. */
  setHighlight(lattice: Lattice | null, selection: Iterable<number>, hover: number): void {
    this.lattice.setHighlight(selection, hover);
    this.influence.show(lattice, hover);
  }

  private follow(lattice: Lattice): void {
    this.lattice.update(lattice);
    if (this.host.evalPoints()) this.evalPoints.update(lattice);
    // the dots follow the model; mid-drag they would lag a frame behind, so they wait for the release
    const hover = this.host.hover();
    if (this.influence.visible || hover >= 0) this.influence.show(lattice, this.host.editing() ? -1 : hover);
  }

  dispose(): void {
    this.lattice.dispose();
    this.evalPoints.dispose();
    this.influence.dispose();
    this.shell.dispose();
    this.others.dispose();
  }
}
