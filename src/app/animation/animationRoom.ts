import type * as THREE from 'three';
import { poseAt, type Lattice } from '../../core/index.js';
import { errorText } from '../shared/errorText.js';
import { AnimationFiles } from '../files/animationFiles.js';
import type { TimelineKeyAction } from '../keyboard/keymap.js';
import type { SceneModel } from '../model/sceneModel.js';
import { OnionSkin } from '../timeline/onionSkin.js';
import { Timeline } from '../timeline/timeline.js';
import { TimelineStrip, type TimelineStripHost } from '../timeline/timelineStrip.js';

/** What the animation room needs from the editor. */
export interface AnimationHost {
  readonly scene: THREE.Object3D;
  model(): SceneModel | null;
  lattice(): Lattice | null;
  /** Every control point was rewritten (a pose): tell the bound model, redraw. */
  posedAll(): void;
  commit(label: string): void;
  /** Rebinds the model to a lattice of another shape (the caller commits). */
  installLattice(lattice: Lattice): void;
  /** Serializes with the editor's other async work. */
  run(job: () => Promise<void>): Promise<void>;
  withOwnLooks<T>(work: () => Promise<T>): Promise<T>;
  requestRender(): void;
  /** False before the first model is in: keys do nothing. */
  ready(): boolean;
  /** A point or gizmo drag is running. */
  busy(): boolean;
  status(text: string): void;
  error(text: string): void;
}

/**
 * The timeline and everything around it: the animation with its playhead (Timeline), the strip under
 * the view, the onion skin, and the animation files (save, load, animated GLB). The editor keeps one and
 * calls `timeline.edited()` / `timeline.follow()` on its edit paths and `timeline.tick()` once a frame.
 */
export class AnimationRoom implements TimelineStripHost {
  readonly timeline: Timeline;
  readonly strip: TimelineStrip;
  readonly onionSkin: OnionSkin;
  readonly files: AnimationFiles;
  private readonly host: AnimationHost;

  constructor(host: AnimationHost) {
    this.host = host;
    this.timeline = new Timeline({
      lattice: () => host.lattice(),
      posed: () => host.posedAll(),
      commit: (label) => host.commit(label),
      status: (t) => host.status(t),
      error: (t) => host.error(t),
      changed: () => this.changed(),
      busy: () => host.busy(),
    });
    this.onionSkin = new OnionSkin(host.scene);
    this.files = new AnimationFiles({
      model: () => host.model(),
      animation: () => this.timeline.animation,
      withOwnLooks: (work) => host.withOwnLooks(work),
      status: (t) => host.status(t),
      error: (t) => host.error(t),
    });
    this.strip = new TimelineStrip(this);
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
        this.host.status(`Loaded ${fileName}: ${animation.keys.length} key${animation.keys.length === 1 ? '' : 's'}`);
      } catch (error) {
        this.host.error(`${fileName}: ${errorText(error)}`);
      }
      this.changed();
    });
  }

  dispose(): void {
    this.timeline.pause();
    this.strip.dispose();
    this.onionSkin.dispose();
  }

  private changed(): void {
    const t = this.timeline;
    if (this.onionSkin?.update(t.animation, t.time, t.onion)) this.host.requestRender();
    this.strip?.refresh();
  }
}
