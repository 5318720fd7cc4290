import * as THREE from 'three';
import type { Lattice } from '../../../core/index.js';
import type { LatticeHelper } from '../../../three/LatticeHelper.js';
import type { EditorEventHub } from '../../events/editorEvents.js';
import type { PointEditor } from '../../pointEdit/pointEditor.js';
import { rowsOrPlanesThrough, type Selection } from '../../shared/selection.js';
import type { Axis } from '../../shared/latticeEdits.js';
import type { Viewport } from '../../viewport/viewport.js';
import { PointerTool } from './pointerTool.js';

/** What picking control points with the pointer needs from the editor. */
export interface PickingHost {
  readonly viewport: Pick<Viewport, 'canvas' | 'camera' | 'controls' | 'requestRender' | 'screenPoints'>;
  readonly selection: Selection;
  /** The selection gizmo, as far as picking defers to it (its handles win over points; see setHover). */
  readonly gizmo: { readonly dragging: boolean; readonly hovering: boolean; yieldToPoint(on: boolean): void };
  readonly points: Pick<PointEditor, 'begin' | 'preview' | 'end' | 'active'>;
  /** Proportional weights for a drag of `selection` (null when proportional editing is off). */
  dragWeights?(selection: readonly number[]): Float64Array | null;
  readonly latticeHelper: Pick<LatticeHelper, 'setHighlight'>;
  lattice(): Lattice;
  /** Clears the message line if it starts with `prefix` (a prompt that goes with a mode). */
  clearPrompt(prefix: string): void;
  /** Points can be picked at all (not in rest-lattice edit mode, not before the first model). */
  pickingEnabled(): boolean;
}

/**
 * The pointer on the control points: hover highlight, click/box selection (and B-key box mode) and
 * dragging the selection in the view plane (through the point editor), via the PointerTool; the
 * selection commands (all, none, rows and planes). Create it before the orbit controls.
 */
export class Picking {
  readonly tool: PointerTool;
  private readonly host: PickingHost;
  private readonly events: EditorEventHub;
  private hovered = -1;
  private box = false;
  private readonly onLeave = () => { if (!this.host.points.active) this.setHover(-1); };

  constructor(host: PickingHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const picking = this;
    const { viewport, selection, gizmo, points } = host;
    this.tool = new PointerTool({
      get canvas() { return viewport.canvas; },
      get camera() { return viewport.camera; },
      get controls() { return viewport.controls; },
      screenPoints: () => this.screenPoints(),
      pointWorld: (i) => new THREE.Vector3().fromArray(host.lattice().points, 3 * i),
      gizmoWantsPointer: () => gizmo.dragging || gizmo.hovering,
      gizmoDragging: () => gizmo.dragging,
      get boxMode() { return picking.boxMode; },
      set boxMode(v: boolean) { picking.boxMode = v; },
      pickingEnabled: () => host.pickingEnabled(),
      isSelected: (i) => selection.has(i),
      select: (indices, additive) => (additive ? selection.add(indices) : selection.set(indices)),
      toggle: (i) => selection.toggle(i),
      clearSelection: () => selection.clear(),
      setHover: (i) => this.setHover(i),
      dragBegin: () => points.begin(selection.toArray(), { weights: host.dragWeights?.(selection.toArray()) ?? null }),
      dragMove: (d) => points.preview(new THREE.Matrix4().makeTranslation(d.x, d.y, d.z).elements),
      dragEnd: () => points.end('Move points'),
    });
    // the pointer left the canvas (onto the panel, out of the window): nothing is hovered any more
    viewport.canvas.addEventListener('pointerleave', this.onLeave);
  }

  /** B-key box mode: the next plain drag draws a rectangle (the panel's checkbox and toolbar show it). */
  get boxMode(): boolean { return this.box; }
  set boxMode(on: boolean) {
    if (on === this.box) return;
    this.box = on;
    // the "drag a rectangle" prompt goes with the mode it describes
    if (!on) this.host.clearPrompt('Box select');
    this.events.emit('changed');
  }

  selectAll(): void { this.host.selection.set(Array.from({ length: this.host.lattice().count }, (_, i) => i)); }
  selectNone(): void { this.host.selection.clear(); }

  /** Extends the selection to the row (along `axis`) or plane (fixed `axis` coordinate) through each selected point. */
  selectRowOrPlane(kind: 'row' | 'plane', axis: Axis): void {
    const sel = this.host.selection.toArray();
    if (sel.length === 0) this.events.emit('status', 'Select a point first');
    else this.host.selection.set(rowsOrPlanesThrough(this.host.lattice().counts, sel, kind, axis));
  }

  /** The point under the pointer, or -1. */
  get hover(): number {
    return this.hovered;
  }

  /** Control points projected into canvas CSS px (cached until the camera or lattice changes). */
  screenPoints(): Float32Array {
    const lattice = this.host.lattice();
    return this.host.viewport.screenPoints(lattice.points, lattice.version);
  }

  /**
   * Highlights point `i` (-1: none). In rotate/scale gizmo modes a point under the pointer wins over the
   * gizmo's middle handle; otherwise a gizmo handle under the pointer wins (no hover shown).
   */
  setHover(i: number): void {
    this.host.gizmo.yieldToPoint(i >= 0);
    if (this.host.gizmo.hovering || this.host.gizmo.dragging) i = -1;
    if (i === this.hovered) return;
    this.hovered = i;
    this.host.latticeHelper.setHighlight(this.host.selection.toArray(), i);
    this.host.viewport.canvas.style.cursor = i >= 0 ? 'pointer' : '';
    this.host.viewport.requestRender();
  }

  dispose(): void {
    this.host.viewport.canvas.removeEventListener('pointerleave', this.onLeave);
    this.tool.dispose();
  }
}
