import type * as THREE from 'three';
import { prmLosses, stringifyLattice, stringifyLatticeFile, type Lattice, type LatticeFileFormat } from '../../core/index.js';
import { ExportCancelled, exportModel, type ExportFormat, type ExportProgress } from '../export/exportModel.js';
import { modelLabel } from '../document/document.js';
import { errorText } from '../shared/errorText.js';
import type { SceneModel } from '../model/sceneModel.js';
import { showProgressBox } from '../widgets/progressBox.js';
import { download } from './download.js';
import type { EditorEventHub } from '../events/editorEvents.js';

/** What saving files needs from the editor. */
export interface FileHost {
  model(): SceneModel | null;
  lattice(): Lattice;
  /** Runs `work` with the model's materials as the model brought them (no x-ray, no wireframe). */
  withOwnLooks<T>(work: () => Promise<T>): Promise<T>;
  /** A material's own look (the values the view style overrides), for exports that only read it. */
  ownLook(material: THREE.Material): Record<string, unknown>;
  /** The objects selected in the outliner (ids, scene order). */
  selectedObjects(): readonly string[];
}

/** Export the deformed model, save the lattice: files the user downloads. */
export class FileActions {
  private readonly host: FileHost;
  private exporting = false;

  private readonly events: EditorEventHub;

  constructor(host: FileHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
  }

  /**
   * Exports the deformed model as `format` and downloads it. The long work runs in a worker behind a
   * progress box with Cancel (no download, nothing else changed); the page stays responsive meanwhile.
   */
  async exportAs(format: ExportFormat): Promise<void> {
    const model = this.host.model();
    if (!model) return;
    if (this.exporting) { this.events.emit('status', 'An export is running (Cancel it first)'); return; }
    const name = `${modelLabel(model.ref)}-deformed.${format}`;
    const latticeText = stringifyLattice(this.host.lattice());
    const box = showProgressBox({
      id: 'export-progress', label: `Exporting ${name}`, barLabel: 'Export progress', cancelTitle: 'Stop the export: nothing is downloaded',
    });
    const upper = format.toUpperCase();
    const show = (p: ExportProgress): void => box.update(p.stage === 'evaluating'
      ? `Exporting ${upper}: deforming ${Math.round((p.fraction ?? 0) * 100)}%…` : `Exporting ${upper}: writing ${name}…`, p.fraction);
    show({ stage: 'writing', fraction: null });
    this.exporting = true;
    try {
      const blob = await exportModel(model, latticeText, format, {
        signal: box.signal, onProgress: show, ownLook: (m) => this.host.ownLook(m), withOwnLooks: (work) => this.host.withOwnLooks(work),
      });
      download(blob, name);
      this.events.emit('status', `Exported ${name}`);
    } catch (error) {
      if (error instanceof ExportCancelled) this.events.emit('status', `Export ${upper} cancelled`);
      else this.events.emit('error', `Export ${upper} failed: ${errorText(error)}`);
    } finally {
      this.exporting = false;
      box.close();
    }
  }

  /**
   * Exports each object selected in the outliner (the only one, when the scene holds one), deformed, as
   * `format`: `<object>-deformed.<format>` each. Runs on the page (a progress box, no Cancel).
   */
  async exportSelected(format: ExportFormat): Promise<void> {
    const model = this.host.model();
    if (!model) return;
    const ids = model.objects.length === 1 ? [model.objects[0]!.id] : this.host.selectedObjects();
    if (ids.length === 0) { this.events.emit('status', 'Select an object in the Objects list to export it alone (the toolbar exports the whole scene)'); return; }
    if (this.exporting) { this.events.emit('status', 'An export is running (Cancel it first)'); return; }
    const latticeText = stringifyLattice(this.host.lattice());
    const upper = format.toUpperCase();
    this.exporting = true;
    const box = showProgressBox({ id: 'export-progress', label: `Exporting ${upper}`, barLabel: 'Export progress', cancelTitle: 'Exporting on the page: it cannot be stopped' });
    (box.element.querySelector('button') as HTMLButtonElement | null)?.setAttribute('disabled', '');
    try {
      const { exportSceneObject } = await import('../export/exportSceneModel.js');
      for (const id of ids) {
        const object = model.objects.find((o) => o.id === id);
        if (!object) continue;
        const name = `${object.name}-deformed.${format}`;
        box.update(`Exporting ${upper}: writing ${name}…`, null);
        const blob = await this.host.withOwnLooks(() => exportSceneObject(model, id, latticeText, format));
        download(blob, name);
        this.events.emit('status', `Exported ${name}`);
      }
    } catch (error) {
      this.events.emit('error', `Export ${upper} failed: ${errorText(error)}`);
    } finally {
      this.exporting = false;
      box.close();
    }
  }

  /**
   * Downloads the lattice as lattice.json, or as PyGeM's lattice.prm; a lattice a .prm cannot hold
   * (another basis, outside mode, a sheared frame) downloads nothing and the error says what it would lose.
   */
  saveLattice(format: LatticeFileFormat = 'json'): void {
    const name = `lattice.${format}`;
    const lattice = this.host.lattice();
    const losses = format === 'prm' ? prmLosses(lattice) : [];
    if (losses.length > 0) {
      this.events.emit('error', `${name}: a PyGeM .prm cannot hold this lattice: it would lose ${losses.join('; ')}. Save lattice writes all of it as .json`);
      return;
    }
    const type = format === 'prm' ? 'text/plain' : 'application/json';
    download(new Blob([stringifyLatticeFile(name, lattice)], { type }), name);
    this.events.emit('status', `Saved ${name}`);
  }
}
