/** A button on a notice: its label says what it does. */
export interface NoticeAction {
  label: string;
  run(): void;
}

export interface NoticeOptions {
  /** One notice per id: showing an id again replaces its text and buttons in place. */
  id: string;
  text: string;
  actions?: readonly NoticeAction[];
  /** With a Dismiss button (default true); a notice without one stays until the code hides it. */
  dismissable?: boolean;
}

/**
 * Persistent notices (role=alert) for what the person must know and the message line would let fade:
 * the autosave failing, a saved session that could not be restored. Unlike the message line they stay
 * until dismissed or hidden, several at once, each with its own buttons. Text goes through textContent.
 */
export class NoticeBar {
  readonly element: HTMLElement;
  private readonly notices = new Map<string, HTMLElement>();

  constructor(element: HTMLElement) {
    this.element = element;
    this.element.hidden = true;
  }

  show(options: NoticeOptions): HTMLElement {
    const notice = this.notices.get(options.id) ?? document.createElement('div');
    notice.className = 'notice';
    notice.dataset.notice = options.id;
    notice.setAttribute('role', 'alert');
    const text = document.createElement('span');
    text.className = 'notice-text';
    text.textContent = options.text;
    const buttons = [...(options.actions ?? [])].map((a) => button(a.label, a.run));
    if (options.dismissable !== false) buttons.push(button('Dismiss', () => this.hide(options.id)));
    notice.replaceChildren(text, ...buttons);
    if (!this.notices.has(options.id)) {
      this.notices.set(options.id, notice);
      this.element.appendChild(notice);
    }
    this.element.hidden = false;
    return notice;
  }

  hide(id: string): void {
    this.notices.get(id)?.remove();
    this.notices.delete(id);
    this.element.hidden = this.notices.size === 0;
  }

  has(id: string): boolean {
    return this.notices.has(id);
  }
}

function button(label: string, run: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = label;
  b.addEventListener('click', run);
  return b;
}
