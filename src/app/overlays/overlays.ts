import type { EditorEventHub } from '../events/editorEvents.js';
import { nextFrame } from '../jobs/nextFrame.js';
import { HelpOverlay } from './help.js';
import { MessageLine } from './message.js';
import { StatsOverlay } from './stats.js';

export interface OverlayElements {
  message: HTMLElement;
  stats: HTMLElement;
  /** Where the help dialog is appended. */
  helpParent: HTMLElement;
}

/** The text over the canvas: the status line (it shows every `status`, `warning` and `error`), the stats line and the `?` help. */
export class Overlays {
  readonly message: MessageLine;
  readonly stats: StatsOverlay;
  readonly help: HelpOverlay;

  constructor(elements: OverlayElements, events: EditorEventHub) {
    this.message = new MessageLine(elements.message);
    this.stats = new StatsOverlay(elements.stats);
    this.help = new HelpOverlay(elements.helpParent);
    events.on('status', (text) => this.message.show(text));
    events.on('error', (text) => this.message.error(text));
    events.on('warning', (text) => this.message.warn(text));
  }

  /** Shows `text` as "working" in both lines, lets the browser paint it, then runs the blocking `job`. */
  async working<T>(text: string, job: () => Promise<T> | T): Promise<T> {
    this.stats.setWorking(text);
    this.message.show(text, 'working');
    await nextFrame();
    try {
      return await job();
    } finally {
      this.stats.setWorking('');
      if (this.message.element.classList.contains('working')) this.message.clear();
    }
  }

  dispose(): void {
    this.help.dispose();
    this.message.dispose();
  }
}
