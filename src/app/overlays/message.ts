/** The status line (`#message`, role=status). Text only: file names and contents never go through innerHTML. */
export class MessageLine {
  readonly element: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(element: HTMLElement) {
    this.element = element;
  }

  /** Shows a message; info messages fade after `ms`, errors stay until the next message. */
  show(text: string, kind: 'info' | 'error' | 'working' = 'info', ms = 4000): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
    this.element.textContent = text;
    this.element.classList.toggle('error', kind === 'error');
    this.element.classList.toggle('working', kind === 'working');
    this.element.hidden = false;
    if (kind === 'info') this.timer = setTimeout(() => this.clear(), ms);
  }

  error(text: string): void {
    this.show(text, 'error');
  }

  clear(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = undefined;
    this.element.textContent = '';
    this.element.classList.remove('error', 'working');
    this.element.hidden = true;
  }

  dispose(): void {
    if (this.timer) clearTimeout(this.timer);
  }
}
