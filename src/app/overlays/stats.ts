/** How often the text may change while only its timings do (ms). */
const REFRESH_MS = 250;

/**
 * The stats in the status bar (`#stats`), in a user's words: vertices, control points, frame time (the
 * last deformation update plus the CPU part of drawing). The breakdown (meshes, update, render, fps) is
 * the tooltip.
 */
export class StatsOverlay {
  readonly element: HTMLElement;
  vertices = 0;
  meshes = 0;
  controlPoints = 0;
  /** The deformation backend's name ('gpu' / 'cpu'). */
  backend = '';
  lastUpdateMs = 0;
  /** CPU time of the last renderer.render call (GPU work is asynchronous and not included). */
  renderMs = 0;
  /** The volume line (surface tool room: volumeText), '' when unknown. */
  volume = '';
  /** Time between the last two played timeline frames (0 when not playing). */
  frameMs = 0;
  private frames = 0;
  private fps = 0;
  private since = 0;
  private working = '';
  /** What the text showed last, less its timings, and when it was written (see render). */
  private shownKey = '';
  private shownAt = -Infinity;
  private trailing: ReturnType<typeof setTimeout> | null = null;
  private verticesText = '';
  private verticesFor = -1;

  constructor(element: HTMLElement) {
    this.element = element;
  }

  setWorking(text: string): void {
    this.working = text;
    this.render();
  }

  /** Call once per rendered frame. */
  frame(now: number): void {
    this.frames++;
    if (now - this.since >= 1000) {
      this.fps = (this.frames * 1000) / (now - this.since || 1);
      this.frames = 0;
      this.since = now;
      this.render();
    }
  }

  /**
   * Writes the text. A drag calls this every step; when only the timings changed since a write less than
   * REFRESH_MS ago, the write waits for the end of that interval (one trailing write), so the DOM changes
   * a few times a second, not per step. Any other change (counts, backend, volume, progress) shows at once.
   */
  render(): void {
    const key = this.key();
    const now = performance.now();
    if (key === this.shownKey && now - this.shownAt < REFRESH_MS) {
      this.trailing ??= setTimeout(() => { this.trailing = null; this.write(); }, REFRESH_MS - (now - this.shownAt));
      return;
    }
    this.write();
  }

  /** Everything the text shows but the timings. */
  private key(): string {
    return `${this.vertices}|${this.controlPoints}|${this.backend}|${this.volume}|${this.frameMs > 0}|${this.working}|${this.meshes}`;
  }

  private write(): void {
    if (this.trailing !== null) { clearTimeout(this.trailing); this.trailing = null; }
    this.shownKey = this.key();
    this.shownAt = performance.now();
    if (this.verticesFor !== this.vertices) {
      this.verticesFor = this.vertices;
      this.verticesText = this.vertices.toLocaleString('en-US');
    }
    const frameMs = this.lastUpdateMs + this.renderMs;
    const shown = [
      `${this.verticesText} vertices`,
      `${this.controlPoints} control points`,
      `${frameMs < 10 ? frameMs.toFixed(1) : frameMs.toFixed(0)} ms per frame`,
      ...(this.backend ? [`${this.backend.toUpperCase()} deform`] : []),
    ];
    if (this.volume) shown.push(this.volume);
    if (this.frameMs > 0) shown.push(`playing: frame ${this.frameMs.toFixed(1)} ms`);
    const main = shown.join(' · ');
    const details = [
      `${this.meshes} mesh${this.meshes === 1 ? '' : 'es'}`,
      `deformation update ${this.lastUpdateMs.toFixed(2)} ms (the core call, last edit)`,
      `render ${this.renderMs.toFixed(1)} ms (CPU side of the last draw)`,
    ];
    // rendering is on demand: a rate only means something while frames are being drawn
    if (this.fps >= 1 && performance.now() - this.since < 1500) details.push(`${this.fps.toFixed(0)} frames per second`);
    this.element.textContent = this.working ? `${this.working} · ${main}` : main;
    this.element.title = details.join('\n');
  }
}
