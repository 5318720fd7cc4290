import type { SubdivisionProgress } from './types.js';

/**
 * A small "Subdividing… [progress] Cancel" box over the top-left of the view while a worker job runs.
 * `signal` aborts when the person presses Cancel (or Escape while the box has focus); `close` removes it.
 */
export interface ProgressPanel {
  readonly signal: AbortSignal;
  readonly element: HTMLElement;
  update(progress: SubdivisionProgress): void;
  close(): void;
}

export function showSubdivisionProgress(level: number, parent: HTMLElement = document.body): ProgressPanel {
  const controller = new AbortController();
  const box = document.createElement('div');
  box.id = 'subdivision-progress';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', `Subdividing to level ${level}`);
  Object.assign(box.style, {
    position: 'fixed', left: '8px', top: '48px', zIndex: '20', display: 'flex', alignItems: 'center', gap: '8px',
    padding: '6px 10px', background: 'rgba(20, 22, 26, 0.85)', borderRadius: '4px', font: '12px system-ui, sans-serif',
    color: '#eee',
  });
  const label = document.createElement('span');
  const bar = document.createElement('progress');
  bar.max = 1;
  bar.value = 0;
  bar.style.width = '140px';
  bar.setAttribute('aria-label', 'Subdivision progress');
  const cancel = document.createElement('button');
  cancel.type = 'button';
  cancel.textContent = 'Cancel';
  cancel.title = 'Stop subdividing and keep the model as it was';
  cancel.addEventListener('click', () => controller.abort());
  box.addEventListener('keydown', (e) => { if (e.key === 'Escape') controller.abort(); });
  box.append(label, bar, cancel);
  parent.append(box);
  const update = (p: SubdivisionProgress): void => {
    const percent = Math.round(p.fraction * 100);
    label.textContent = p.level <= level ? `Subdividing: level ${Math.max(1, p.level)} of ${level}… ${percent}%` : `Subdividing: finishing… ${percent}%`;
    bar.value = p.fraction;
    box.dataset.percent = String(percent);
  };
  update({ fraction: 0, level: 0 });
  return { signal: controller.signal, element: box, update, close: () => box.remove() };
}
