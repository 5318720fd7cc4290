import { stringifyLattice, type Lattice } from '../../core/index.js';
import { exportSceneModel, type ExportFormat } from '../assets/exportModel.js';
import { modelLabel } from '../document/document.js';
import { errorText } from '../errorText.js';
import type { SceneModel } from '../model.js';
import { download } from './download.js';

/** What saving files needs from the editor. */
export interface FileHost {
  model(): SceneModel | null;
  lattice(): Lattice;
  /** Runs `work` with the model's materials as the model brought them (no x-ray, no wireframe). */
  withOwnLooks<T>(work: () => Promise<T>): Promise<T>;
  status(text: string): void;
  error(text: string): void;
}

/** Export the deformed model, save the lattice: files the user downloads. */
export class FileActions {
  private readonly host: FileHost;

  constructor(host: FileHost) {
    this.host = host;
  }

  async exportAs(format: ExportFormat): Promise<void> {
    const model = this.host.model();
    if (!model) return;
    const name = `${modelLabel(model.ref)}-deformed.${format}`;
    try {
      const blob = await this.host.withOwnLooks(() => exportSceneModel(model, stringifyLattice(this.host.lattice()), format));
      download(blob, name);
      this.host.status(`Exported ${name}`);
    } catch (error) {
      this.host.error(`Export ${format.toUpperCase()} failed: ${errorText(error)}`);
    }
  }

  saveLattice(): void {
    download(new Blob([stringifyLattice(this.host.lattice())], { type: 'application/json' }), 'lattice.json');
    this.host.status('Saved lattice.json');
  }
}
