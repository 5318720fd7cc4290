/**
 * The small "<what>… [bar] Cancel" box over the top-left of the view while long work runs (subdivision,
 * import, binding). `signal` aborts when the person presses Cancel or Escape (anywhere on the page while
 * the box is up); `close` removes it and its key listener.
 */
export interface ProgressBox {
  readonly signal: AbortSignal;
  readonly element: HTMLElement;
  /** Shows `text` and the bar at `fraction` (0..1; the box's data-percent follows). */
  set(text: string, fraction: number): void;
  close(): void;
}

export interface ProgressBoxOptions {
  id: string;
  /** The box's accessible name ("Importing scan.ply"). */
  label: string;
  /** The bar's accessible name. */
  barLabel: string;
  /** The Cancel button's tooltip. */
  cancelTitle: string;
  parent?: HTMLElement;
}

export function showProgressBox(options: ProgressBoxOptions): ProgressBox {
  const controller = new AbortController();
  const box = document.createElement('div');
  box.id = options.id;
  box.className = 'job-progress';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', options.label);
  Object.assign(box.style, {
    position: 'fixed', left: '8px', top: '48px', zIndex: '20', display: 'flex', alignItems: 'center', gap: '8px',
    padding: '6px 10px', background: 'rgba(20, 22, 26, 0.85)', borderRadius: '4px', font: '12px system-ui, sans-serif',
    color: '#eee',
  });
  const text = document.createElement('span');
  text.setAttribute('role', 'status');
  const bar = document.createElement('progress');
  bar.max = 1;
  bar.value = 0;
  bar.style.width = '140px';
  bar.setAttribute('aria-label', options.barLabel);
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
  (options.parent ?? document.body).append(box);
  const set = (label: string, fraction: number): void => {
    const f = Math.min(1, Math.max(0, fraction));
    text.textContent = label;
    bar.value = f;
    box.dataset.percent = String(Math.round(f * 100));
  };
  return {
    signal: controller.signal,
    element: box,
    set,
    close: () => {
      window.removeEventListener('keydown', onKey, true);
      box.remove();
    },
  };
}
