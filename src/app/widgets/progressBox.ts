/**
 * The small "<what>… [bar] Cancel" box at the top-left of the view, under the message line, while long
 * work runs (subdivision, import, binding, export). `signal` aborts when the person presses Cancel or
 * Escape (anywhere on the page while the box is up); `update` sets the text and the bar (a null
 * fraction: a running bar of unknown length); `close` removes the box and its key listener.
 */
export interface ProgressBox {
  readonly signal: AbortSignal;
  readonly element: HTMLElement;
  update(text: string, fraction: number | null): void;
  close(): void;
}

export interface ProgressBoxOptions {
  /** The box's element id (tests find it by this). */
  id: string;
  /** What the box is for (its accessible name: "Importing scan.ply"). */
  label: string;
  /** The bar's accessible name. */
  barLabel: string;
  /** The Cancel button's tooltip: what cancelling keeps. */
  cancelTitle: string;
}

export function showProgressBox(options: ProgressBoxOptions, parent: HTMLElement = document.body): ProgressBox {
  const controller = new AbortController();
  const box = document.createElement('div');
  box.id = options.id;
  box.className = 'job-progress';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', options.label);
  Object.assign(box.style, {
    position: 'fixed', left: '8px', top: '84px', zIndex: '20', display: 'flex', alignItems: 'center', gap: '8px',
    padding: '6px 10px', background: 'rgba(20, 22, 26, 0.85)', borderRadius: '4px', font: '12px system-ui, sans-serif',
    color: '#eee',
  });
  const text = document.createElement('span');
  text.setAttribute('role', 'status');
  // a drawn bar, not <progress>: Chromium paints an unstyled <progress> at 0 % as one full white bar
  const bar = document.createElement('div');
  bar.setAttribute('role', 'progressbar');
  bar.setAttribute('aria-label', options.barLabel);
  bar.setAttribute('aria-valuemin', '0');
  bar.setAttribute('aria-valuemax', '1');
  Object.assign(bar.style, {
    width: '140px', height: '8px', background: '#3a3f47', border: '1px solid #5a606b', borderRadius: '4px', overflow: 'hidden',
  });
  const fill = document.createElement('div');
  Object.assign(fill.style, { width: '0', height: '100%', background: '#4aa3ff' });
  bar.append(fill);
  let running: Animation | null = null;
  const cancel = document.createElement('button');
  cancel.type = 'button';
  cancel.textContent = 'Cancel';
  cancel.title = `${options.cancelTitle} (Esc)`;
  cancel.addEventListener('click', () => controller.abort());
  // capture phase on window: before the editor's own Escape (select none), which is harmless after it
  const onKey = (e: KeyboardEvent): void => {
    if (e.key !== 'Escape' || controller.signal.aborted) return;
    e.preventDefault();
    controller.abort();
  };
  window.addEventListener('keydown', onKey, true);
  box.append(text, bar, cancel);
  parent.append(box);
  const update = (label: string, fraction: number | null): void => {
    text.textContent = label;
    if (fraction === null) {
      // indeterminate: a short block sweeping to and fro
      bar.removeAttribute('aria-valuenow');
      delete box.dataset.percent;
      fill.style.width = '30%';
      running ??= typeof fill.animate === 'function'
        ? fill.animate([{ marginLeft: '0%' }, { marginLeft: '70%' }], { duration: 900, iterations: Infinity, direction: 'alternate' })
        : null;
    } else {
      const f = Math.min(1, Math.max(0, fraction));
      running?.cancel();
      running = null;
      fill.style.width = `${f * 100}%`;
      bar.setAttribute('aria-valuenow', String(f));
      box.dataset.percent = String(Math.round(f * 100));
    }
  };
  return {
    signal: controller.signal,
    element: box,
    update,
    close: () => {
      window.removeEventListener('keydown', onKey, true);
      box.remove();
    },
  };
}
