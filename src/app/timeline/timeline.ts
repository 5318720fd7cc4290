import {
  applyPoseAt, createAnimation, deleteKey, keyIndexAt, moveKey, parseAnimation, setKey, shapeKey, stringifyAnimation,
  withFps, withInterpolation, type Interpolation, type Lattice, type LatticeAnimation,
} from '../../core/index.js';
import { adaptAnimation } from './adaptAnimation.js';
import { errorText } from '../shared/errorText.js';
import { advance, DEFAULT_FPS, editDisposition, playRangeOf, snapToFrame, stepFrame } from './timelineModel.js';
import type { EditorEventHub } from '../events/editorEvents.js';

/** What the timeline needs from the editor. */
export interface TimelineHost {
  /** The live lattice (null before a model is in). */
  lattice(): Lattice | null;
  /** Every control point of the live lattice was rewritten (a pose): tell the bound model, redraw. */
  posed(): void;
  /** Record the document (the animation is part of it) as one undo step. */
  commit(label: string): void;
  /** True mid-drag: playback holds still so the drag is not overwritten. */
  busy(): boolean;
  /**
   * The scene's other lattices, each keyed in its own animation: the playhead poses them too (`poseAt`,
   * true when one was posed; the host tells their objects) and play loops over all their keys.
   */
  others?: { animations(): readonly LatticeAnimation[]; poseAt(t: number): boolean };
}

/**
 * The editor's animation and its playhead: keys (a core LatticeAnimation, null until the first key),
 * the time, play/pause with loop, auto-key, onion skin, the selected key. Key edits are the core's pure
 * edits and each is one undo step (the animation is part of the document). Moving the playhead writes
 * the pose into the live lattice (applyPoseAt) and tells the bound model all points changed, so an
 * unkeyed edit is discarded by the next scrub or play, as in Blender.
 */
export class Timeline {
  private readonly host: TimelineHost;
  private current: LatticeAnimation | null = null;
  private text: string | undefined;
  private scratch: { points: Float64Array; weights: Float64Array } | null = null;
  private lastTick = 0;
  time = 0;
  playing = false;
  autoKey = false;
  onion = false;
  /** The key index the strip highlights (Delete / Alt+K act on it), −1 for none. */
  selectedKey = -1;
  /** Milliseconds between the last two played frames (0 when not playing). */
  frameMs = 0;

  private readonly events: EditorEventHub;

  /**
   * Emits `status` / `warning` / `error`, and `timelineChanged` whenever what the strip shows changed;
   * every completed point edit (`pointsEdited`) goes through `edited`.
   */
  constructor(host: TimelineHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
    events.on('pointsEdited', () => this.edited());
  }

  get animation(): LatticeAnimation | null {
    return this.current;
  }

  get fps(): number {
    return this.current?.fps ?? DEFAULT_FPS;
  }

  /** The animation file text the document stores (cached per animation), undefined without keys. */
  documentText(): string | undefined {
    if (this.current && this.text === undefined) this.text = stringifyAnimation(this.current);
    return this.current ? this.text : undefined;
  }

  /** Takes an animation from a document (undo, restore); a text that no longer parses clears it. */
  adoptText(text: string | undefined): void {
    if (text === this.documentText()) return;
    this.pause();
    try {
      this.replace(text === undefined ? null : parseAnimation(text, 'the saved animation'));
      if (text !== undefined) this.text = text;
    } catch (error) {
      this.replace(null);
      this.events.emit('error', `The animation could not be restored: ${errorText(error)}`);
    }
    this.events.emit('timelineChanged');
  }

  /** Keeps the keys on the live lattice's shape after a structure edit (resample / reshape). */
  follow(lattice: Lattice): void {
    if (this.current) this.replace(adaptAnimation(this.current, lattice));
  }

  /**
   * A structure edit replaced the lattice: another shape carries the keys over (follow); the same
   * shape (Reset, a loaded lattice of this shape) is an edit of the points like any other.
   */
  structureEdited(lattice: Lattice): void {
    if (this.current && shapeKey(this.current.shape) === shapeKey(lattice)) this.edited();
    else this.follow(lattice);
  }

  /** No animation (a new model, New). */
  clear(): void {
    this.pause();
    this.replace(null);
    this.time = 0;
    this.events.emit('timelineChanged');
  }

  /** Installs a loaded animation as it is (the caller rebinds the lattice to its shape). */
  load(animation: LatticeAnimation): void {
    this.pause();
    this.replace(animation);
    this.time = animation.keys[0]!.time;
  }

  // ------------------------------------------------------------ keys (each one undo step)

  /** K / I: the live lattice becomes the key at the playhead (inserted or replaced). */
  setKey(): void {
    const lattice = this.host.lattice();
    if (!lattice) return;
    const t = snapToFrame(this.time, this.fps);
    this.time = t;
    const replacing = this.current ? keyIndexAt(this.current, t) >= 0 : false;
    this.replace(this.current ? setKey(this.current, t, lattice) : createAnimation({ lattice, fps: DEFAULT_FPS, keys: [{ time: t, points: lattice.points }] }));
    this.selectedKey = keyIndexAt(this.current!, t);
    this.host.commit(replacing ? 'Replace key' : 'Set key');
    this.events.emit('status', `${replacing ? 'Replaced the key' : 'Key set'} at ${formatTime(t, this.fps)}`);
    this.events.emit('timelineChanged');
  }

  /** Deletes key `index` (default: the selected key, else the key under the playhead). */
  deleteKey(index = this.selectedKey >= 0 ? this.selectedKey : (this.current ? keyIndexAt(this.current, this.time) : -1)): void {
    const a = this.current;
    if (!a || index < 0 || index >= a.keys.length) {
      this.events.emit('status', 'Select a key (click its diamond) or put the playhead on one to delete it');
      return;
    }
    const t = a.keys[index]!.time;
    this.replace(a.keys.length === 1 ? null : deleteKey(a, index));
    this.selectedKey = -1;
    this.host.commit('Delete key');
    this.events.emit('status', `Deleted the key at ${formatTime(t, this.fps)}`);
    this.showPose();
  }

  /** Drags key `index` to `time` (snapped to a frame); landing on another key is refused. */
  moveKey(index: number, time: number): void {
    const a = this.current;
    if (!a) return;
    const t = snapToFrame(time, a.fps);
    if (Math.abs(a.keys[index]!.time - t) < 1e-12) return;
    try {
      this.replace(moveKey(a, index, t));
    } catch (error) {
      this.events.emit('error', `Move key: ${errorText(error)}`);
      this.events.emit('timelineChanged');
      return;
    }
    this.selectedKey = keyIndexAt(this.current!, t);
    this.host.commit('Move key');
    this.showPose();
  }

  setInterpolation(interpolation: Interpolation): void {
    if (!this.current || this.current.interpolation === interpolation) return;
    this.replace(withInterpolation(this.current, interpolation));
    this.host.commit('Interpolation');
    this.showPose();
  }

  setFps(fps: number): void {
    if (!this.current || !(fps > 0) || this.current.fps === fps) return;
    this.replace(withFps(this.current, fps));
    this.host.commit('Frame rate');
    this.events.emit('timelineChanged');
  }

  selectKey(index: number): void {
    this.selectedKey = index;
    this.events.emit('timelineChanged');
  }

  // ------------------------------------------------------------ the playhead

  /** Scrub: the playhead to `t` (snapped to a frame), the lattice to the pose there. */
  setTime(t: number): void {
    this.time = snapToFrame(t, this.fps);
    this.showPose();
  }

  step(direction: -1 | 1): void {
    this.pause();
    this.setTime(stepFrame(this.time, this.fps, direction));
  }

  togglePlay(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  play(): void {
    const range = this.range();
    if (!range) {
      this.events.emit('status', 'Set two keys at different times to play');
      return;
    }
    if (this.time < range[0] || this.time >= range[1]) this.time = range[0];
    this.playing = true;
    this.lastTick = 0;
    this.events.emit('timelineChanged');
  }

  pause(): void {
    if (!this.playing) return;
    this.playing = false;
    this.frameMs = 0;
    this.time = snapToFrame(this.time, this.fps);
    this.showPose();
  }

  /** Once per display frame (requestAnimationFrame, before the deformer runs): advance and pose. */
  tick(now: number): void {
    const range = this.range();
    if (!this.playing || !range) return;
    if (this.host.busy()) {
      this.lastTick = 0; // resume from here after the drag, without a jump
      return;
    }
    if (this.lastTick > 0) {
      this.frameMs = now - this.lastTick;
      this.time = advance(this.time, this.frameMs / 1000, range);
    }
    this.lastTick = now;
    this.showPose();
  }

  /**
   * A point edit completed (before its undo step is recorded; `pointsEdited`, or a same-shape structure
   * edit): on a key it is that key, between keys auto-key inserts one, else it is shown but not keyed
   * (a warning says so, which the editing tool's own "done" of the same task does not replace).
   */
  edited(): void {
    const lattice = this.host.lattice();
    if (!lattice || !this.current) return;
    if (this.playing) {
      // an edit during playback stops it where it is (pause() would pose over the edit)
      this.playing = false;
      this.frameMs = 0;
    }
    const t = snapToFrame(this.time, this.fps);
    this.time = t;
    const what = editDisposition(this.current, t, this.autoKey);
    if (what === 'key' || what === 'autokey') {
      this.replace(setKey(this.current, t, lattice));
      this.selectedKey = keyIndexAt(this.current, t);
      if (what === 'autokey') this.events.emit('status', `Auto-key: key set at ${formatTime(t, this.fps)}`);
      this.events.emit('timelineChanged');
    } else if (what === 'unkeyed') {
      this.events.emit('warning', `Not keyed: the playhead is between keys. Press K to key this pose; scrubbing or playing discards it (or turn on auto-key)`);
    }
  }

  /** The looped range over the active lattice's keys and the other lattices'. */
  private range(): [number, number] | null {
    const others = this.host.others?.animations() ?? [];
    return playRangeOf(this.current ? [this.current, ...others] : others);
  }

  /** The pose at the playhead into the live lattice, and each other lattice's from its own keys. */
  private showPose(): void {
    const lattice = this.host.lattice();
    if (lattice && this.current) {
      if (lattice.points.length !== this.current.shape.points.length) this.follow(lattice);
      const n = this.current!.shape.points.length;
      if (!this.scratch || this.scratch.points.length !== n || this.scratch.weights.length < this.current.keys.length) {
        this.scratch = { points: new Float64Array(n), weights: new Float64Array(Math.max(8, this.current.keys.length)) };
      }
      applyPoseAt(lattice, this.current, this.time, this.scratch);
      this.host.posed();
    }
    if (lattice) this.host.others?.poseAt(this.time);
    this.events.emit('timelineChanged');
  }

  private replace(animation: LatticeAnimation | null): void {
    if (animation !== this.current) this.text = undefined;
    this.current = animation;
    if (!animation || this.selectedKey >= animation.keys.length) this.selectedKey = -1;
  }
}

/** "1.25 s · frame 30" */
export function formatTime(t: number, fps: number): string {
  return `${t.toFixed(2)} s · frame ${Math.round(t * fps)}`;
}
