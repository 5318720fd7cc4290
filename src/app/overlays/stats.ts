/** The small `#stats` overlay: vertex count, ms per deformation update, fps. */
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
  private frames = 0;
  private fps = 0;
  private since = 0;
  private working = '';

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

  render(): void {
    const parts = [
      `${this.vertices.toLocaleString('en-US')} vertices`,
      `${this.meshes} mesh${this.meshes === 1 ? '' : 'es'}`,
      `${this.controlPoints} control points`,
      ...(this.backend ? [`${this.backend.toUpperCase()} deform`] : []),
      `update ${this.lastUpdateMs.toFixed(2)} ms`,
      `render ${this.renderMs.toFixed(1)} ms`,
    ];
    // rendering is on demand: a rate only means something while frames are being drawn
    if (this.fps >= 1 && performance.now() - this.since < 1500) parts.push(`${this.fps.toFixed(0)} fps`);
    this.element.textContent = this.working ? `${this.working} · ${parts.join(' · ')}` : parts.join(' · ');
  }
}
