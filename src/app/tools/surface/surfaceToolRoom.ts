import type * as THREE from 'three';
import type { Lattice } from '../../../core/index.js';
import { errorText } from '../../shared/errorText.js';
import type { SceneModel } from '../../model/sceneModel.js';
import { PinSet } from '../../pins/pinSet.js';
import { pinsKept, restBox, type PinObject } from '../../pins/pinsKept.js';
import { SurfaceMarkers } from '../../pins/surfaceMarkers.js';
import { modelTriangles, type ModelTriangles } from '../../volume/modelTriangles.js';
import { VolumePreserver } from '../../volume/volumePreserver.js';
import { VolumeReadout, type VolumeNumbers } from '../../volume/volumeReadout.js';
import { SurfacePicker } from './surfacePick.js';
import { SurfaceTool, type SurfaceSettings } from './surfaceTool.js';
import type { EditorEventHub } from '../../events/editorEvents.js';
import type { ViewportToolHost } from '../viewportToolHost.js';

/** Above this many vertices the BVH is built with a message first. */
const BIG_MESH = 200_000;

/** What the surface room needs from the editor. */
export interface SurfaceRoomHost extends ViewportToolHost {
  readonly scene: THREE.Object3D;
  lattice(): Lattice | null;
  /** An edit (any drag) is running. */
  editing(): boolean;
  /** Deform what is pending now. */
  flush(): void;
  /** Record one undo step (after deforming what is pending). */
  commit(label: string): void;
  showVolume(n: VolumeNumbers): void;
}

/** The panel's view of the surface tool (its own "Surface" folder). */
export interface SurfacePanelHost {
  readonly surfaceMode: boolean;
  readonly settings: Readonly<SurfaceSettings>;
  readonly pinCount: number;
  readonly closed: boolean;
  setSurfaceMode(on: boolean): void;
  setSurfaceSettings(changes: Partial<SurfaceSettings>): void;
  clearPins(): void;
}

/**
 * The surface tool's room: the tool, its picker (BVH over the deformed mesh), the pins and their markers,
 * the volume readout and preserve-volume for control-point edits. The editor tells it when a model comes
 * in (`modelInstalled`) and after every deform (`deformed`), keeps the volume after each commit, and
 * edits only through the host and `latticeMoved`.
 */
export class SurfaceRoom implements SurfacePanelHost {
  readonly pins = new PinSet();
  readonly markers = new SurfaceMarkers();
  readonly tool: SurfaceTool;
  readonly readout: VolumeReadout;
  private readonly host: SurfaceRoomHost;
  private mode = false;
  private mesh: ModelTriangles | null = null;
  private picker: SurfacePicker | null = null;
  /** The objects of the model last installed (their rest boxes), to tell which pins an object change keeps. */
  private objectsSeen: PinObject[] | null = null;
  private deformerSeen: SceneModel['deformer'] | null = null;
  /** Preserve volume for control-point edits: its own keeper cache and the volume of the last commit. */
  private readonly pointPreserver = new VolumePreserver();
  /** Control points the running point edit wrote (preserve volume leaves them where the user put them). */
  private readonly pointEditMoved = new Set<number>();

  private readonly events: EditorEventHub;

  constructor(host: SurfaceRoomHost, events: EditorEventHub) {
    this.host = host;
    this.events = events;
    host.scene.add(this.markers);
    this.readout = new VolumeReadout(
      {
        deformed: () => host.model()?.deformer.deformedPositionsInRoot() ?? null,
        lattice: () => host.lattice(),
        // while the CPU shape is being evaluated on workers (a new model or subdivision) the readout waits for it
        busy: () => host.editing() || (host.model()?.deformer.settlingOffThread ?? false),
        deformedAtHand: () => host.model()?.deformer.cpuShapeCurrent ?? true,
      },
      // several objects: the outliner shows each one's volume, so the panel redraws
      (n) => { host.showVolume(n); if (n.objects) events.emit('changed'); },
    );
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const room = this;
    this.tool = new SurfaceTool({
      canvas: host.canvas, camera: host.camera,
      get controls() { return host.controls; }, // the orbit controls come after the tool's listener
      pins: this.pins, markers: this.markers,
      active: () => room.mode && host.ready() && !!host.model(),
      gizmoWantsPointer: () => host.gizmoWantsPointer(),
      lattice: () => host.lattice()!,
      picker: () => room.pickerNow(),
      mesh: () => room.mesh,
      closed: () => room.readout.isClosed,
      moved: (i) => events.emit('latticeMoved', Array.from(i)),
      finish: (label) => { events.emit('pointsEdited'); host.commit(label); }, // the timeline keys it or warns
      flush: () => host.flush(),
      pinsChanged: (label) => { room.updateMarkers(); host.commit(label); events.emit('changed'); },
      requestRender: () => events.emit('renderRequested'),
    }, events);
    events.on('modelInstalled', () => this.modelInstalled(host.model()));
    events.on('deformed', () => this.deformed());
    events.on('committed', () => this.keepVolume());
  }

  get surfaceMode(): boolean { return this.mode; }
  get settings(): Readonly<SurfaceSettings> { return this.tool.settings; }
  get pinCount(): number { return this.pins.count; }
  get closed(): boolean { return this.readout.isClosed; }
  /** The model's triangles (the deformer's vertex order), for the weight brush's neighbours. */
  get triangles(): ModelTriangles | null { return this.mesh; }

  setSurfaceMode(on: boolean): void {
    if (on === this.mode) return;
    this.tool.cancel();
    this.mode = on;
    if (!on) this.tool.setHover(null);
    this.events.emit('status', on
      ? 'Surface tool: drag the model itself · Alt+click or P pins a point · Esc cancels a drag · D leaves'
      : 'Back to control points');
    if (on && !this.picker && this.mesh && this.mesh.vertexCount > BIG_MESH) {
      // building the BVH blocks (~3 s at 1M vertices on a slow machine): say so and paint first
      this.events.emit('status', `Surface tool: indexing ${(this.mesh.index.length / 3).toLocaleString('en-US')} triangles for picking…`);
      setTimeout(() => {
        this.pickerNow();
        if (this.mode) this.events.emit('status', 'Surface tool ready: drag the model · Alt+click or P pins · Esc cancels · D leaves');
      }, 50);
    }
    this.events.emit('changed');
  }

  toggle(): void { this.setSurfaceMode(!this.mode); }

  setSurfaceSettings(changes: Partial<SurfaceSettings>): void {
    Object.assign(this.tool.settings, changes);
    if (changes.preserveVolume) {
      if (!this.readout.isClosed) this.events.emit('status', 'Preserve volume needs a closed mesh: this one is open');
      else this.keepVolume();
    }
    this.events.emit('changed');
  }

  clearPins(): void {
    if (this.pins.count === 0) return;
    this.pins.clear();
    this.updateMarkers();
    this.host.commit('Clear pins');
    this.events.emit('changed');
  }

  /** Shows a document's pins (undo/redo, restore). */
  showPins(flat: readonly number[] | undefined): void {
    if (this.pins.equals(flat)) return;
    this.pins.set(flat);
    this.updateMarkers();
    this.events.emit('changed');
  }

  /** A model or lattice came in: a new model gets a new picker and readout and loses the old pins. */
  modelInstalled(model: SceneModel | null): void {
    this.tool.modelChanged();
    this.pointPreserver.reset();
    // same geometry, another lattice: the triangles stand (subdivision makes a new deformer)
    if ((model?.deformer ?? null) === this.deformerSeen) return;
    this.deformerSeen = model?.deformer ?? null;
    this.picker?.dispose();
    this.picker = null;
    this.mesh = model ? modelTriangles(model) : null;
    this.readout.setMesh(this.mesh);
    // pins on an object taken out (or on a replaced model) go; pins on the objects that stay, stay
    const objects = model && this.mesh ? pinObjects(model, this.mesh) : null;
    if (this.objectsSeen && objects) this.pins.set(pinsKept(this.pins.toArray(), this.objectsSeen, objects));
    this.objectsSeen = objects;
  }

  /** The deformer ran: the BVH is stale (refitted at the next pick), markers follow, volume re-read soon. */
  deformed(): void {
    if (!this.tool.dragging) this.picker?.stale();
    this.updateMarkers();
    this.readout.changed();
  }

  /** Preserve volume is on for control-point edits (and possible). */
  get preservingPoints(): boolean {
    return this.tool.settings.preserveVolume && this.readout.isClosed && !!this.mesh;
  }

  /** Records the volume to keep through the next control-point edit (after every commit). */
  keepVolume(): void {
    const lattice = this.host.lattice();
    if (!this.preservingPoints || !lattice) return;
    try {
      this.pointPreserver.begin(this.mesh!, lattice);
    } catch (error) {
      this.events.emit('error', `Preserve volume: ${errorText(error)}`);
    }
  }

  /** A control-point edit step moved `indices` (preserve volume corrects around them). */
  pointEditStep(indices: readonly number[]): void {
    for (const i of indices) this.pointEditMoved.add(i);
    this.afterPointEdit(indices, false);
  }

  /** The control-point edit ended: the volume restored around every point it moved. */
  pointEditDone(): void {
    this.afterPointEdit([...this.pointEditMoved], true);
    this.pointEditMoved.clear();
  }

  /**
   * After a control-point edit step: restores the volume with the other control points (the ones the
   * user moved stay). Every step up to 200k vertices, else only when the edit ends (`final`).
   */
  afterPointEdit(indices: readonly number[], final: boolean): void {
    if (!this.preservingPoints || this.tool.dragging) return;
    if (!final && !VolumePreserver.everyStep(this.mesh!.vertexCount)) return;
    try {
      this.events.emit('latticeMoved', Array.from(this.pointPreserver.correctAround(this.mesh!, this.host.lattice()!, indices)));
    } catch (error) {
      this.events.emit('error', `Preserve volume: ${errorText(error)}`);
    }
  }

  /** The BVH, built on the first pick (about a second at 1M vertices: only for users of the tool or the brush). */
  pickerNow(): SurfacePicker | null {
    const model = this.host.model();
    if (!this.picker && this.mesh && model) {
      const deformer = model.deformer;
      // several objects: a hidden one (its holder) is not picked; the mesh's objects are the model's, in order
      const ranges = this.mesh.objects;
      const shown = ranges && ((v: number) => model.objects[ranges.findIndex((o) => v < o.endVertex)]?.holder.visible !== false);
      this.picker = new SurfacePicker(this.mesh, () => deformer.deformedPositionsInRoot(), shown);
    }
    return this.picker;
  }

  private updateMarkers(): void {
    const lattice = this.host.lattice();
    if (lattice) this.markers.updatePins(this.pins, lattice);
    this.events.emit('renderRequested');
  }

  dispose(): void {
    this.tool.dispose();
    this.picker?.dispose();
    this.readout.dispose();
    this.markers.removeFromParent();
    this.markers.dispose();
  }
}

/** The model's objects with their rest boxes (one object: the whole model). */
function pinObjects(model: SceneModel, mesh: ModelTriangles): PinObject[] {
  const ranges = mesh.objects ?? [{ id: model.objects[0]?.id ?? '', firstVertex: 0, endVertex: mesh.vertexCount }];
  return ranges.map((r, i) => ({ id: r.id, ref: model.objects[i]?.ref ?? model.ref, box: restBox(mesh.rest, r.firstVertex, r.endVertex) }));
}
