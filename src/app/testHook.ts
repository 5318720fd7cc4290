import type { Editor } from './editor.js';

declare global {
  interface Window {
    __latticework?: LatticeworkHook;
  }
}

/**
 * `window.__latticework`: a small, stable surface for browser tests, the benchmark and developers. Not in
 * the production bundle's main chunk: main.ts imports this module only when the page URL has `?testHook`.
 */
export interface LatticeworkHook {
  ready: boolean;
  controlPointCount(): number;
  controlPoint(i: number): [number, number, number];
  controlPointToScreen(i: number): [number, number];
  selection(): number[];
  deformedPositions(): number[];
  expectedPositions(): number[];
  latticeJson(): string;
  modelInfo(): { name: string; vertices: number; meshes: number };
  stats(): { lastUpdateMs: number; vertices: number };
  setModel(name: string, options?: { detail?: number }): Promise<void>;
  moveControlPoints(indices: number[], delta: [number, number, number]): number;
  /** The deformation backend in use ('gpu' / 'cpu') and switching it (as the panel's `backend`). */
  backend(): string;
  setBackend(name: 'cpu' | 'gpu'): Promise<void>;
  /** Main-thread ms of the last drawn frame: bringing edits in (beforeFrame) and renderer.render. */
  frameTiming(): { beforeFrameMs: number; renderMs: number; frames: number };
  /** Brings the CPU shape up to date (what an export does first; the GPU backend evaluates on the CPU here). Returns ms. */
  settle(): number;
}

/** Puts the hook on `window.__latticework`. */
export function installTestHook(editor: Editor): LatticeworkHook {
  const hook = createTestHook(editor);
  window.__latticework = hook;
  return hook;
}

function createTestHook(editor: Editor): LatticeworkHook {
  return {
    get ready() {
      return editor.ready && !!editor.model;
    },
    controlPointCount: () => editor.lattice.count,
    controlPoint: (i) => editor.lattice.getPoint(i),
    controlPointToScreen: (i) => {
      const s = editor.picking.screenPoints();
      const r = editor.viewport.canvas.getBoundingClientRect();
      return [r.left + window.scrollX + s[3 * i]!, r.top + window.scrollY + s[3 * i + 1]!];
    },
    selection: () => editor.selection.toArray(),
    deformedPositions: () => Array.from(editor.model?.deformer.deformedPositionsInRoot() ?? []),
    expectedPositions: () => {
      const out: number[] = [];
      const rest = editor.model?.deformer.restPositionArrays() ?? [];
      for (const arr of rest) {
        for (let i = 0; i < arr.length; i += 3) out.push(...editor.lattice.evaluate([arr[i]!, arr[i + 1]!, arr[i + 2]!]));
      }
      return out;
    },
    latticeJson: () => editor.doc?.lattice ?? '',
    modelInfo: () => ({
      name: editor.model ? editor.model.ref.name : '',
      vertices: editor.model?.deformer.vertexCount ?? 0,
      meshes: editor.model?.deformer.meshCount ?? 0,
    }),
    stats: () => ({ lastUpdateMs: editor.overlays.stats.lastUpdateMs, vertices: editor.model?.deformer.vertexCount ?? 0 }),
    setModel: (name, options) => editor.setModel(name, options ?? {}),
    moveControlPoints: (indices, delta) => editor.points.move(indices, delta),
    backend: () => editor.backend.name,
    setBackend: (name) => editor.setBackend(name),
    frameTiming: () => ({ ...editor.viewport.timing }),
    settle: () => editor.model?.deformer.settle() ?? 0,
  };
}
