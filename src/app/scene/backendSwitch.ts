import type * as THREE from 'three';
import { FfdError, type Lattice } from '../../core/index.js';
import type { DeformBackend } from '../../three/DeformBackend.js';
import { chooseBackend, type BackendName, type BackendRequest } from './backendChoice.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import type { BoundModel } from './boundModel.js';
import { StackBackend } from './latticeStack.js';

/** Why a scene with lattice stacks deforms on the CPU (the status line says it). */
export const STACKED_ON_CPU = 'Several lattices in the scene: deforming it on the CPU (the GPU shader does not chain lattices yet); back on the GPU with one lattice';

export interface BackendSwitchHost {
  readonly renderer: THREE.WebGLRenderer;
  /** Takes `backendFor` as its hook: a rebind asks it first. */
  readonly bound: Pick<BoundModel, 'switchBackend' | 'latticeOrNull' | 'backendFor' | 'stacked'>;
  /** The stats line names the backend. */
  readonly stats: { backend: string };
  run(job: () => Promise<void>): Promise<void>;
  working(text: string, job: () => void): Promise<void>;
}

/** Why `backend` refuses to bind `lattice` (its FfdError, e.g. a shape the shader does not take yet), or null. */
export function bindRefusal(backend: DeformBackend, lattice: Lattice): string | null {
  try {
    backend.bind(lattice, [0, 0, 0]).dispose();
    return null;
  } catch (error) {
    if (error instanceof FfdError) return error.message;
    throw error;
  }
}

/**
 * The model's deformation backend: chosen at start (?backend=, GPU where it runs), switchable later. A
 * lattice the GPU backend refuses (a cylinder or sphere before the shader takes them) deforms on the CPU,
 * with a status line; once a lattice it takes is back (a box), the model returns to the GPU it was on.
 */
export class BackendSwitch {
  backend: DeformBackend;
  /** The backend asked for (at start or in the panel); null for a backend handed in (tests), never swapped. */
  private wanted: BackendName | null;

  constructor(private readonly host: BackendSwitchHost, private readonly events: EditorEventHub, request: DeformBackend | BackendRequest) {
    const choice = typeof request === 'string' ? chooseBackend(request, host.renderer) : null;
    const given = request as DeformBackend;
    // a CPU backend handed in reads the stacks too
    this.backend = choice ? choice.backend : given.inShader || given instanceof StackBackend ? given : new StackBackend(given);
    this.wanted = choice ? choice.name : null;
    if (choice?.fallback) events.emit('status', choice.fallback);
    host.stats.backend = this.backend.name;
    host.bound.backendFor = (lattice) => this.backendFor(lattice);
  }

  /**
   * The backend the model must move to before binding `lattice` (the asked-for GPU refuses it: the CPU;
   * the GPU takes it again: the GPU), or null to stay; `null` stands for a fresh fit (a box). Becomes the
   * live backend; says so on the status line.
   */
  backendFor(lattice: Lattice | null): DeformBackend | null {
    if (this.wanted !== 'gpu') return null;
    const gpu = this.backend.name === 'gpu' ? this.backend : chooseBackend('gpu', this.host.renderer).backend;
    // a box always binds on the GPU the renderer runs: probe only the others
    const stacked = this.host.bound.stacked;
    const refusal = !stacked && gpu.name === 'gpu' && lattice && lattice.shape.kind !== 'box' ? bindRefusal(gpu, lattice) : null;
    const next = refusal || stacked ? chooseBackend('cpu', this.host.renderer).backend : gpu;
    if (next.name === this.backend.name) return null;
    this.backend = next;
    this.host.stats.backend = next.name;
    this.events.emit('status', stacked ? STACKED_ON_CPU : refusal
      ? `Deforming the ${lattice!.shape.kind} lattice on the CPU (the GPU backend refuses it: ${refusal}); back on the GPU for a box`
      : 'Back on the GPU: it takes this lattice');
    return next;
  }

  /** Moves the model to the CPU or GPU deformation backend (not undoable: the shape is the same). */
  switchTo(name: BackendName): Promise<void> {
    const h = this.host;
    const events = this.events;
    return h.run(async () => {
      if (name === this.backend.name) { this.wanted = name; return; }
      const choice = chooseBackend(name, h.renderer);
      if (choice.fallback) events.emit('error', choice.fallback);
      if (choice.name === this.backend.name) { events.emit('changed'); return; }
      this.wanted = choice.name;
      if (choice.name === 'gpu' && h.bound.stacked) { events.emit('status', STACKED_ON_CPU); events.emit('changed'); return; }
      const lattice = h.bound.latticeOrNull;
      const refusal = lattice && lattice.shape.kind !== 'box' ? bindRefusal(choice.backend, lattice) : null;
      if (refusal) {
        events.emit('status', `The ${lattice!.shape.kind} lattice stays on the CPU (the GPU backend refuses it: ${refusal}); the GPU takes over for a box`);
        events.emit('changed');
        return;
      }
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
