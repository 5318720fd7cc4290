import { latticeVolumeRatio, meshVolume, signedVolume, type Lattice } from '../../core/index.js';
import type { ClosednessReply, ClosednessRequest } from './closednessWorker.js';
import type { ModelTriangles } from './modelTriangles.js';
import { objectVolumeText, restVolumeOf, type ObjectVolume } from './objectVolumes.js';

/** What the stats line shows about volume. */
export interface VolumeNumbers {
  /** Enclosed volume of the deformed model (NaN for an open mesh). */
  volume: number;
  /** Enclosed volume of the rest model (NaN for an open mesh). */
  restVolume: number;
  closed: boolean;
  /** ∫ det J over the lattice box / box volume; NaN for a cylinder or sphere (the core computes it for boxes only). */
  latticeRatio: number;
  /** A scene of several objects: each one's numbers (ModelTriangles.objects' order); `volume` is their sum. */
  objects?: ObjectVolumeNumbers[];
}

/** One object's volume now and at rest (NaN for an open object). */
export interface ObjectVolumeNumbers { id: string; volume: number; restVolume: number; closed: boolean }

/**
 * "volume 1.234 (+0.56%) · lattice vol ×1.002" for a closed model; nothing for an open one (the default
 * teapot), where no volume is enclosed and a line about one would only be jargon.
 */
export function volumeText(n: VolumeNumbers | null): string {
  if (!n || !n.closed) return '';
  const ratio = Number.isNaN(n.latticeRatio) ? '' : ` · lattice vol ×${n.latticeRatio.toFixed(3)}`;
  return `volume ${objectVolumeText(n)}${ratio}`;
}

/**
 * The volume readout, computed when the deformation settles rather than per frame (signedVolume is
 * ~36 ms at 1M vertices): `changed()` after each deform schedules one computation `delay` ms later
 * (throttled: further changes in that window ride along). During an edit it updates live only where
 * that is cheap: the CPU backend's shape, at most `liveLimit` vertices. Closedness is decided once per model.
 */
export class VolumeReadout {
  private mesh: ModelTriangles | null = null;
  private closed = false;
  private restVolume = NaN;
  /** Per object (a scene of several): closedness and rest volume, decided with the model's. */
  private perObject: ObjectVolume[] = [];
  private timer: ReturnType<typeof setTimeout> | undefined;
  private last: VolumeNumbers | null = null;
  /** The closedness worker of the current mesh while it runs (big meshes). */
  private worker: Worker | null = null;

  constructor(
    private readonly source: {
      deformed(): Float32Array | null;
      lattice(): Lattice | null;
      /** An edit is running: above `liveLimit` vertices, or when `deformed()` would evaluate, the readout waits for its end. */
      busy?(): boolean;
      /**
       * Whether `deformed()` is at hand (the CPU backend's live shape) rather than a full evaluation by the
       * core (the GPU backend's CPU shape, out of date while the vertex shader deforms): absent = at hand.
       */
      deformedAtHand?(): boolean;
    },
    private readonly show: (n: VolumeNumbers) => void,
    private readonly delay = 200,
    private readonly liveLimit = 200_000,
    private readonly workerLimit = 100_000,
  ) {}

  /**
   * A new model (or subdivision level): closedness and rest volume once. Above `workerLimit` vertices
   * (where Workers exist) they are decided in a worker, so a big import does not block the page; until
   * the answer comes the mesh counts as open (no volume shown, preserve volume unavailable).
   */
  setMesh(mesh: ModelTriangles | null): void {
    this.mesh = mesh;
    this.worker?.terminate();
    this.worker = null;
    this.perObject = [];
    if (!mesh) return;
    const ranges = mesh.objects?.map((o) => ({ start: o.start, end: o.end }));
    if (mesh.vertexCount > this.workerLimit && typeof Worker !== 'undefined') {
      this.closed = false;
      this.restVolume = NaN;
      const worker = new Worker(new URL('./closednessWorker.ts', import.meta.url), { type: 'module', name: 'volume-closedness' });
      this.worker = worker;
      worker.onmessage = (event: MessageEvent<ClosednessReply>) => {
        worker.terminate();
        if (this.worker !== worker || this.mesh !== mesh) return;
        this.worker = null;
        this.closed = event.data.closed;
        this.restVolume = event.data.restVolume;
        this.perObject = event.data.objects ?? [];
        this.sumRestVolumes();
        this.changed();
      };
      const request: ClosednessRequest = { rest: mesh.rest, index: mesh.index, objects: ranges };
      worker.postMessage(request);
      this.changed();
      return;
    }
    // closedness on the welded copy; the volume on the same positions the deformed readout uses
    this.closed = meshVolume(mesh.weldedRest, mesh.index).closed;
    this.restVolume = this.closed ? signedVolume(mesh.rest, mesh.index) : NaN;
    this.perObject = ranges?.map((r) => restVolumeOf(mesh.weldedRest, mesh.rest, mesh.index.subarray(r.start, r.end))) ?? [];
    this.sumRestVolumes();
    this.changed();
  }

  get numbers(): VolumeNumbers | null {
    return this.last;
  }

  get isClosed(): boolean {
    return this.closed;
  }

  changed(): void {
    if (this.timer !== undefined) return;
    const tick = () => {
      // mid-edit, only a sum over a live CPU shape of a modest model: evaluating the shape on the CPU (the
      // GPU backend: ~20 ms at 100k vertices) or summing ~1M vertices would cost the drag frames
      const costly = (this.mesh?.vertexCount ?? 0) > this.liveLimit || this.source.deformedAtHand?.() === false;
      if (this.source.busy?.() && costly) {
        this.timer = setTimeout(tick, this.delay);
        return;
      }
      this.timer = undefined;
      this.computeNow();
    };
    this.timer = setTimeout(tick, this.delay);
  }

  /** Computes and shows the numbers now (tests, the end of a preserve-volume drag). */
  computeNow(): VolumeNumbers | null {
    const lattice = this.source.lattice();
    const deformed = this.source.deformed();
    if (!this.mesh || !lattice || !deformed || deformed.length !== this.mesh.rest.length) return null;
    const latticeRatio = lattice.shape.kind === 'box' ? latticeVolumeRatio(lattice) : NaN;
    const objects = this.objectNumbers(deformed);
    // several objects: the scene's volume is the sum of theirs (one pass over the triangles, not two)
    const volume = !this.closed ? NaN : objects ? objects.reduce((sum, o) => sum + o.volume, 0) : signedVolume(deformed, this.mesh.index);
    this.last = { volume, restVolume: this.restVolume, closed: this.closed, latticeRatio, ...(objects ? { objects } : {}) };
    this.show(this.last);
    return this.last;
  }

  /** Several objects: the rest volume is the sum of theirs, as the live volume is (the same rounding: +0.00% at rest). */
  private sumRestVolumes(): void {
    if (this.closed && this.perObject.length > 0) this.restVolume = this.perObject.reduce((sum, o) => sum + o.restVolume, 0);
  }

  /** Each object's numbers (closed ones summed over their own triangles), or undefined for one object. */
  private objectNumbers(deformed: Float32Array): ObjectVolumeNumbers[] | undefined {
    const objects = this.mesh?.objects;
    if (!objects || this.perObject.length !== objects.length) return undefined;
    return objects.map((o, i) => {
      const { closed, restVolume } = this.perObject[i]!;
      return { id: o.id, closed, restVolume, volume: closed ? signedVolume(deformed, this.mesh!.index.subarray(o.start, o.end)) : NaN };
    });
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
  }
}
