/** The status line (`#message`, role=status). Text only: file names and contents never go through innerHTML. */
export class MessageLine {
  readonly element: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | undefined;
  /** Set while a warning holds the line for the rest of its task (plain info then waits its turn). */
  private hold: ReturnType<typeof setTimeout> | undefined;

  constructor(element: HTMLElement) {
    this.element = element;
  }

  /**
   * Shows a message; info messages fade after `ms`, warnings after 10 s, errors stay until the next
   * message. Plain info shown in the same task as a warning, after it, is dropped.
   */
  show(text: string, kind: 'info' | 'warning' | 'error' | 'working' = 'info', ms = kind === 'warning' ? 10_000 : 4000): void {
    if (kind === 'info' && this.hold !== undefined) return;
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
    this.element.textContent = text;
    this.element.classList.toggle('error', kind === 'error');
    this.element.classList.toggle('warning', kind === 'warning');
    this.element.classList.toggle('working', kind === 'working');
    this.element.hidden = false;
    if (kind === 'info' || kind === 'warning') this.timer = setTimeout(() => this.clear(), ms);
  }

  /** A warning: shown over any plain info the same task shows after it (a tool's "done"). */
  warn(text: string): void {
    this.show(text, 'warning');
    if (this.hold !== undefined) clearTimeout(this.hold);
    this.hold = setTimeout(() => { this.hold = undefined; }, 0); // the next task may replace it
  }

  error(text: string): void {
    this.show(text, 'error');
  }

  clear(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
    this.element.textContent = '';
    this.element.classList.remove('error', 'warning', 'working');
    this.element.hidden = true;
  }

  dispose(): void {
    if (this.timer) clearTimeout(this.timer);
    if (this.hold !== undefined) clearTimeout(this.hold);
  }
}
