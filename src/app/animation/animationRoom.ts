import type * as THREE from 'three';
import { poseAt, type Lattice } from '../../core/index.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import { errorText } from '../shared/errorText.js';
import { AnimationFiles } from '../files/animationFiles.js';
import type { TimelineKeyAction } from '../keyboard/keymap.js';
import type { SceneModel } from '../model/sceneModel.js';
import { OnionSkin } from '../timeline/onionSkin.js';
import type { AnimatedLattice, LatticeSet } from '../scene/latticeSet.js';
import { Timeline, type TimelineHost } from '../timeline/timeline.js';
import { TimelineStrip, type TimelineStripHost } from '../timeline/timelineStrip.js';

/** What the animation room needs from the editor. */
export interface AnimationHost {
  readonly scene: THREE.Object3D;
  model(): SceneModel | null;
  lattice(): Lattice | null;
  commit(label: string): void;
  /** Rebinds the model to a lattice of another shape (the caller commits). */
  installLattice(lattice: Lattice): void;
  /** Serializes with the editor's other async work. */
  run(job: () => Promise<void>): Promise<void>;
  withOwnLooks<T>(work: () => Promise<T>): Promise<T>;
  /** False before the first model is in: keys do nothing. */
  ready(): boolean;
  /** A point or gizmo drag is running. */
  busy(): boolean;
  /**
   * The scene's lattices and stacks: the playhead poses the other lattices from their own keys with the
   * active one (TimelineHost.others), and the animated GLB of a stacked scene bakes through them.
   */
  lattices?: { readonly lattices: LatticeSet; poseOthersAt(t: number): boolean };
}

/**
 * The timeline and everything around it: the animation with its playhead (Timeline), the strip under
 * the view, the onion skin, and the animation files (save, load, animated GLB). The editor keeps one,
 * announces every point edit on the hub (`pointsEdited`, which the timeline takes), and calls
 * `timeline.follow()` on structure edits and `timeline.tick()` once a frame.
 */
export class AnimationRoom implements TimelineStripHost {
  readonly timeline: Timeline;
  readonly strip: TimelineStrip;
  readonly onionSkin: OnionSkin;
  readonly files: AnimationFiles;
  private readonly host: AnimationHost;
  private readonly events: EditorEventHub;
  private allPoints: number[] = [];

  constructor(host: AnimationHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
    this.timeline = new Timeline({
      lattice: () => host.lattice(),
      posed: () => this.posedAll(),
      commit: (label) => host.commit(label),
      busy: () => host.busy(),
      ...(host.lattices ? { others: this.others(host.lattices) } : {}),
    }, events);
    this.onionSkin = new OnionSkin(host.scene);
    this.files = new AnimationFiles({
      model: () => host.model(),
      animation: () => this.timeline.animation,
      withOwnLooks: (work) => host.withOwnLooks(work),
      ...(host.lattices ? { stacks: () => this.stacks(host.lattices!.lattices) } : {}),
    }, events);
    this.strip = new TimelineStrip(this);
    events.on('timelineChanged', () => this.changed());
  }


  key(action: TimelineKeyAction): void {
    if (!this.host.ready()) return;
    const t = this.timeline;
    if (action === 'playPause') t.togglePlay();
    else if (action === 'stepBack') t.step(-1);
    else if (action === 'stepForward') t.step(1);
    else if (action === 'setKey') t.setKey();
    else t.deleteKey();
  }

  setOnion(on: boolean): void {
    this.timeline.onion = on;
    this.changed();
  }

  saveAnimation(): void { this.files.save(); }
  exportAnimatedGlb(): void { void this.files.exportGlb(); }

  /**
   * Loads an animation file. Its lattice shape (frame, counts, bases) replaces the document's lattice,
   * as "Load lattice" does, and the lattice shows its first key: one undo step. Nothing is resampled, so
   * the file's poses stay exact; a file that does not parse is refused with the parser's message.
   */
  loadAnimationText(fileName: string, text: string): void {
    const animation = this.files.parse(fileName, text);
    if (!animation) return;
    void this.host.run(async () => {
      try {
        this.timeline.load(animation);
        this.host.installLattice(poseAt(animation, animation.keys[0]!.time));
        this.host.commit('Load animation');
        this.events.emit('status', `Loaded ${fileName}: ${animation.keys.length} key${animation.keys.length === 1 ? '' : 's'}`);
      } catch (error) {
        this.events.emit('error', `${fileName}: ${errorText(error)}`);
      }
      this.changed();
    });
  }

  dispose(): void {
    this.timeline.pause();
    this.strip.dispose();
    this.onionSkin.dispose();
  }

  /** A pose rewrote every control point: all of them to the deformer, and a new frame. */
  private posedAll(): void {
    const n = this.host.lattice()?.count ?? 0;
    if (this.allPoints.length !== n) this.allPoints = Array.from({ length: n }, (_, i) => i);
    this.events.emit('latticeMoved', this.allPoints);
    this.events.emit('renderRequested');
  }

  /** The other lattices for the timeline: their keys (the play range) and their poses (a new frame when one moved). */
  private others(scene: NonNullable<AnimationHost['lattices']>): NonNullable<TimelineHost['others']> {
    return {
      animations: () => scene.lattices.otherAnimations(),
      poseAt: (t) => {
        const posed = scene.poseOthersAt(t);
        if (posed) this.events.emit('renderRequested');
        return posed;
      },
    };
  }

  /** Every lattice with its keys (the active one's: the timeline's) and each object's stack. */
  private stacks(set: LatticeSet): { lattices: AnimatedLattice[]; stackOf(objectId: string): readonly string[] } {
    return { lattices: set.animated(this.timeline.animation), stackOf: (id) => set.stackOf(id) };
  }

  private changed(): void {
    const t = this.timeline;
    if (this.onionSkin?.update(t.animation, t.time, t.onion)) this.events.emit('renderRequested');
    this.strip?.refresh();
  }
}
