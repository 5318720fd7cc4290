import type * as THREE from 'three';
import type { DeformBackend } from '../../three/DeformBackend.js';
import { chooseBackend, type BackendName, type BackendRequest } from './backendChoice.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import type { BoundModel } from './boundModel.js';

export interface BackendSwitchHost {
  readonly renderer: THREE.WebGLRenderer;
  readonly bound: Pick<BoundModel, 'switchBackend'>;
  /** The stats line names the backend. */
  readonly stats: { backend: string };
  run(job: () => Promise<void>): Promise<void>;
  working(text: string, job: () => void): Promise<void>;
}

/** The model's deformation backend: chosen at start (?backend=, GPU where it runs), switchable later. */
export class BackendSwitch {
  backend: DeformBackend;

  constructor(private readonly host: BackendSwitchHost, private readonly events: EditorEventHub, request: DeformBackend | BackendRequest) {
    const choice = typeof request === 'string' ? chooseBackend(request, host.renderer) : null;
    this.backend = choice ? choice.backend : (request as DeformBackend);
    if (choice?.fallback) events.emit('status', choice.fallback);
    host.stats.backend = this.backend.name;
  }

  /** Moves the model to the CPU or GPU deformation backend (not undoable: the shape is the same). */
  switchTo(name: BackendName): Promise<void> {
    const h = this.host;
    const events = this.events;
    return h.run(async () => {
      if (name === this.backend.name) return;
      const choice = chooseBackend(name, h.renderer);
      if (choice.fallback) events.emit('error', choice.fallback);
      if (choice.name === this.backend.name) { events.emit('changed'); return; }
      await h.working(`Switching to the ${choice.name.toUpperCase()} backend…`, () => {
        this.backend = choice.backend;
        h.stats.backend = choice.name;
        h.bound.switchBackend(choice.backend);
      });
      events.emit('status', `Deforming on the ${choice.name.toUpperCase()}`);
      events.emit('changed');
    });
  }
}
