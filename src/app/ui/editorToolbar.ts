import type { ExportFormat } from '../export/exportModel.js';
import type { GizmoMode } from '../tools/gizmo/gizmo.js';
import { confirmDialog } from '../widgets/confirmDialog.js';
import { Toolbar } from './toolbar.js';

/** What the toolbar's buttons do and show (the editor and the page hand this in). */
export interface ToolbarHost {
  openImport(): void;
  openLoadLattice(): void;
  exportAs(format: ExportFormat): Promise<void>;
  saveLattice(): void;
  /** Replaces the document by the default one (one undo step). */
  newDocument(): Promise<void>;
  /** Whether "New" would throw away work (asks first). */
  hasEdits(): boolean;
  undo(): void;
  redo(): void;
  undoLabel(): string | undefined;
  redoLabel(): string | undefined;
  selectAll(): void;
  selectNone(): void;
  boxMode(): boolean;
  setBoxMode(on: boolean): void;
  gizmoMode(): GizmoMode;
  setGizmoMode(mode: GizmoMode): void;
  frame(): void;
  toggleHelp(): void;
}

/**
 * The default toolbar: File (import, export, lattice files, new) · Undo/Redo · selection · gizmo modes ·
 * view. Returns the Toolbar so other features add their buttons with `toolbar.add({...})`.
 */
export function createEditorToolbar(element: HTMLElement, host: ToolbarHost, dialogParent: HTMLElement = document.body): Toolbar {
  const t = new Toolbar(element);
  t.add({ group: 'file', label: 'Import…', title: 'Import a model: OBJ, STL, PLY, glTF, GLB (or drop a file on the page)', run: () => host.openImport() });
  t.caption('file', 'Export');
  for (const f of ['obj', 'stl', 'ply', 'glb'] as const) {
    const name = f.toUpperCase();
    t.add({ group: 'file', label: name, ariaLabel: `Export ${name}`, title: `Export the deformed model as ${name} (downloads <model>-deformed.${f})`, run: () => void host.exportAs(f) });
  }
  t.add({ group: 'file', label: 'Save lattice', title: 'Download the lattice as lattice.json (ffd deform reads it)', run: () => host.saveLattice() });
  t.add({ group: 'file', label: 'Load lattice…', title: 'Load a lattice .json onto this model (one undo step)', run: () => host.openLoadLattice() });
  t.add({
    group: 'file', label: 'New', title: 'Start over with the teapot (one undo step: Ctrl+Z brings your work back)',
    run: () => {
      if (!host.hasEdits()) { void host.newDocument(); return; }
      void confirmDialog(dialogParent, {
        title: 'Start a new document?',
        text: 'This replaces the model and the lattice with the default teapot. Undo (Ctrl+Z) brings your work back.',
        confirm: 'New', cancel: 'Cancel',
      }).then((yes) => { if (yes) void host.newDocument(); });
    },
  });
  t.add({ group: 'history', label: 'Undo', title: 'Undo (Ctrl+Z)', run: () => host.undo(), enabled: () => host.undoLabel() !== undefined });
  t.add({ group: 'history', label: 'Redo', title: 'Redo (Ctrl+Shift+Z)', run: () => host.redo(), enabled: () => host.redoLabel() !== undefined });
  t.add({ group: 'select', label: 'Box', ariaLabel: 'Box select', title: 'Box select: drag a rectangle on the canvas (B; Shift+drag adds)', run: () => host.setBoxMode(!host.boxMode()), active: () => host.boxMode() });
  t.add({ group: 'select', label: 'All', ariaLabel: 'Select all', title: 'Select all control points (A)', run: () => host.selectAll() });
  t.add({ group: 'select', label: 'None', ariaLabel: 'Select none', title: 'Select none (Alt+A or Escape)', run: () => host.selectNone() });
  const modes: [GizmoMode, string, string][] = [['translate', 'Move', 'G'], ['rotate', 'Rotate', 'R'], ['scale', 'Scale', 'S']];
  for (const [mode, label, key] of modes) {
    t.add({ group: 'transform', label, title: `Gizmo: ${label.toLowerCase()} the selection (${key})`, run: () => host.setGizmoMode(mode), active: () => host.gizmoMode() === mode });
  }
  t.add({ group: 'view', label: 'Frame', ariaLabel: 'Frame lattice', title: 'Fit the view to the lattice (F)', run: () => host.frame() });
  t.add({ group: 'view', label: '?', ariaLabel: 'Shortcuts', title: 'Keyboard shortcuts (?)', run: () => host.toggleHelp() });
  return t;
}
