import { latticeVolumeRatio, meshVolume, signedVolume, type Lattice } from '../../core/index.js';
import type { ClosednessReply, ClosednessRequest } from './closednessWorker.js';
import type { ModelTriangles } from './modelTriangles.js';

/** What the stats line shows about volume. */
export interface VolumeNumbers {
  /** Enclosed volume of the deformed model (NaN for an open mesh). */
  volume: number;
  /** Enclosed volume of the rest model (NaN for an open mesh). */
  restVolume: number;
  closed: boolean;
  /** ∫ det J over the lattice box / box volume; NaN for a cylinder or sphere (the core computes it for boxes only). */
  latticeRatio: number;
}

/**
 * "volume 1.234 (+0.56%) · lattice vol ×1.002" for a closed model; nothing for an open one (the default
 * teapot), where no volume is enclosed and a line about one would only be jargon.
 */
export function volumeText(n: VolumeNumbers | null): string {
  if (!n || !n.closed) return '';
  const ratio = Number.isNaN(n.latticeRatio) ? '' : ` · lattice vol ×${n.latticeRatio.toFixed(3)}`;
  const pct = n.restVolume !== 0 ? ((n.volume - n.restVolume) / Math.abs(n.restVolume)) * 100 : 0;
  const sign = pct >= 0 ? '+' : '−';
  return `volume ${n.volume.toPrecision(5)} (${sign}${Math.abs(pct).toFixed(2)}%)${ratio}`;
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
    if (!mesh) return;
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
        this.changed();
      };
      const request: ClosednessRequest = { rest: mesh.rest, index: mesh.index };
      worker.postMessage(request);
      this.changed();
      return;
    }
    // closedness on the welded copy; the volume on the same positions the deformed readout uses
    this.closed = meshVolume(mesh.weldedRest, mesh.index).closed;
    this.restVolume = this.closed ? signedVolume(mesh.rest, mesh.index) : NaN;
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
    const volume = this.closed ? signedVolume(deformed, this.mesh.index) : NaN;
    this.last = { volume, restVolume: this.restVolume, closed: this.closed, latticeRatio: lattice.shape.kind === 'box' ? latticeVolumeRatio(lattice) : NaN };
    this.show(this.last);
    return this.last;
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    if (this.timer !== undefined) clearTimeout(this.timer);
    this.timer = undefined;
  }
}
