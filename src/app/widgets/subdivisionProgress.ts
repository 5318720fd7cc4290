import { showProgressBox } from './progressBox.js';
import type { SubdivisionProgress } from '../assets/subdivision/types.js';

/**
 * A small "Subdividing… [progress] Cancel" box over the top-left of the view while a worker job runs
 * (ui/progressBox.ts). `signal` aborts when the person presses Cancel (or Escape while the box has
 * focus); `close` removes it.
 */
export interface ProgressPanel {
  readonly signal: AbortSignal;
  readonly element: HTMLElement;
  update(progress: SubdivisionProgress): void;
  close(): void;
}

export function showSubdivisionProgress(level: number, parent: HTMLElement = document.body): ProgressPanel {
  const box = showProgressBox({
    id: 'subdivision-progress', label: `Subdividing to level ${level}`, barLabel: 'Subdivision progress',
    cancelTitle: 'Stop subdividing and keep the model as it was',
  }, parent);
  const update = (p: SubdivisionProgress): void => {
    const percent = Math.round(p.fraction * 100);
    box.update(p.level <= level ? `Subdividing: level ${Math.max(1, p.level)} of ${level}… ${percent}%` : `Subdividing: finishing… ${percent}%`, p.fraction);
  };
  update({ fraction: 0, level: 0 });
  return { signal: box.signal, element: box.element, update, close: box.close };
}
