import type { Lattice } from '../../core/index.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import { gridUnder, type Viewport } from './viewport.js';

/** What framing the view reads. */
export interface FramingHost {
  lattice(): Lattice | null;
  /** The deformed model's bounds in root space ([minX, minY, minZ, maxX, maxY, maxZ]), or null with none. */
  modelBounds(): ArrayLike<number> | null;
}

/** Fits the view to the lattice and lays the floor grid under the model. */
export class Framing {
  constructor(private readonly viewport: Pick<Viewport, 'frame' | 'placeGrid'>, private readonly host: FramingHost,
    private readonly events: EditorEventHub) {}

  /** Fits the view to the lattice; `moveCamera` false keeps the camera where it is (and autosaves nothing). */
  frame(moveCamera = true): void {
    const lattice = this.host.lattice();
    if (!lattice) return;
    this.viewport.frame(lattice.points, moveCamera);
    this.placeGrid();
    if (moveCamera) this.events.emit('settingsChanged'); // the camera is autosaved
  }

  /** The floor grid under the model's lowest point (a lattice over part of a model must not cut it). */
  placeGrid(): void {
    const bounds = this.host.modelBounds();
    if (bounds && bounds[0]! <= bounds[3]!) this.viewport.placeGrid(gridUnder(bounds));
  }
}
