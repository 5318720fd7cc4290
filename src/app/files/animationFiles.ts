import { parseAnimation, stringifyAnimation, type LatticeAnimation } from '../../core/index.js';
import { EDITOR_MAX_COUNT, modelLabel } from '../document/document.js';
import { errorText } from '../shared/errorText.js';
import type { SceneModel } from '../model/sceneModel.js';
import { ExportCancelled, exportAnimated, exportStackedAnimated } from '../export/exportModel.js';
import type { AnimatedLattice } from '../scene/latticeSet.js';
import { showProgressBox } from '../widgets/progressBox.js';
import { download } from './download.js';
import type { EditorEventHub } from '../events/editorEvents.js';

/** What the animation files need from the editor. */
export interface AnimationFileHost {
  model(): SceneModel | null;
  animation(): LatticeAnimation | null;
  /** Runs `work` with the model's own materials (no x-ray, no volume colours). */
  withOwnLooks<T>(work: () => Promise<T>): Promise<T>;
  /** The scene's lattices with their keys and each object's stack (a stacked scene bakes through them). */
  stacks?(): { lattices: AnimatedLattice[]; stackOf(objectId: string): readonly string[] };
}

/** Save the animation file, export the animated GLB; parse a loaded file (the editor installs it). */
export class AnimationFiles {
  private readonly host: AnimationFileHost;

  private readonly events: EditorEventHub;

  constructor(host: AnimationFileHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
  }

  save(): void {
    const a = this.host.animation();
    if (!a) {
      this.events.emit('status', 'No animation yet: set a key (K) first');
      return;
    }
    download(new Blob([stringifyAnimation(a)], { type: 'application/json' }), 'animation.json');
    this.events.emit('status', 'Saved animation.json');
  }

  /** The animation in `text`, or null after reporting the parser's message (which names the field). */
  parse(fileName: string, text: string): LatticeAnimation | null {
    try {
      const a = parseAnimation(text, fileName);
      const big = a.shape.counts.findIndex((n) => n > EDITOR_MAX_COUNT);
      if (big >= 0) throw new Error(`${fileName}: counts[${big}] is ${a.shape.counts[big]}; the editor edits up to ${EDITOR_MAX_COUNT} control points per axis`);
      return a;
    } catch (error) {
      const m = errorText(error);
      this.events.emit('error', m.includes(fileName) ? m : `${fileName}: ${m}`);
      return null;
    }
  }

  async exportGlb(): Promise<void> {
    const model = this.host.model();
    const a = this.host.animation();
    if (!model) return;
    // a stacked scene bakes frames through each object's stack, from every lattice's keys
    const stacked = model.stacked ? this.host.stacks?.() : undefined;
    if (model.stacked && !stacked) {
      this.events.emit('error', 'Export GLB (animated): the scene has several lattices and this editor cannot read its stacks (Export GLB writes the current pose)');
      return;
    }
    if (!a && !stacked?.lattices.some((l) => l.animation)) {
      this.events.emit('status', 'No animation yet: set keys (K) first; Export GLB in the File folder writes the current pose');
      return;
    }
    const name = `${modelLabel(model.ref)}-animated.glb`;
    const box = showProgressBox({ id: 'export-progress', label: `Exporting ${name}`, barLabel: 'Export progress', cancelTitle: 'Stop the export: nothing is downloaded' });
    box.update(stacked ? `Exporting ${name}: baking the lattice stacks frame by frame…` : `Exporting ${name}: baking ${a!.keys.length} key${a!.keys.length === 1 ? '' : 's'}…`, null);
    try {
      const options = { signal: box.signal, withOwnLooks: <T>(work: () => Promise<T>) => this.host.withOwnLooks(work) };
      const out = stacked ? await exportStackedAnimated(model, stacked.lattices, (id) => stacked.stackOf(id), options) : await exportAnimated(model, a!, options);
      download(out.blob, name);
      const sparse = out.report.sparseAccessors ? `, ${out.report.sparseAccessors} sparse` : '';
      const targets = 'frames' in out ? out.frames : a!.keys.length;
      const what = `${targets} ${'frames' in out ? 'frame ' : ''}morph target${targets === 1 ? '' : 's'}`;
      this.events.emit('status', `Exported ${name}: ${what} on ${out.report.primitives} primitive${out.report.primitives === 1 ? '' : 's'}${sparse}`
        + (out.warnings.length ? ` (${out.warnings.length} warning${out.warnings.length === 1 ? '' : 's'}: ${out.warnings[0]})` : ''));
    } catch (error) {
      if (error instanceof ExportCancelled) this.events.emit('status', 'Export GLB (animated) cancelled');
      else this.events.emit('error', `Export GLB (animated) failed: ${errorText(error)}`);
    } finally {
      box.close();
    }
  }
}
