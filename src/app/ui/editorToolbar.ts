import type { LatticeFileFormat } from '../../core/index.js';
import type { ExportFormat } from '../export/exportModel.js';
import type { GizmoMode } from '../tools/gizmo/gizmo.js';
import { confirmDialog } from '../widgets/confirmDialog.js';
import type { KeyAction } from '../keyboard/keymap.js';
import { keyText } from '../keyboard/keyNames.js';
import { Toolbar, type ToolbarButton } from './toolbar.js';

/** What the toolbar's buttons do and show (the editor and the page hand this in). */
export interface ToolbarHost {
  openImport(): void;
  openLoadLattice(): void;
  exportAs(format: ExportFormat): Promise<void>;
  saveLattice(format?: LatticeFileFormat): void;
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

/** A toolbar button and the keymap action whose key its tooltip names; or a caption inside a group. */
export type EditorToolbarItem = (ToolbarButton & { readonly action?: KeyAction }) | { readonly group: string; readonly caption: string };

/** "Undo (Ctrl+Z)": the tooltip with the keys the keymap gives the action today (`note` follows them). */
function titled(title: string, action: KeyAction, note = ''): { title: string; action: KeyAction } {
  return { title: `${title} (${keyText(action)}${note})`, action };
}

/**
 * The default toolbar's items, in order: File (import, export, lattice files, new) · Undo/Redo · selection ·
 * gizmo modes · view. Tooltips take their keys from the keymap (keyNames.ts), so they cannot drift from it.
 */
export function editorToolbarItems(host: ToolbarHost, dialogParent: HTMLElement): EditorToolbarItem[] {
  const items: EditorToolbarItem[] = [];
  items.push({ group: 'file', label: 'Import…', title: 'Import a model: OBJ, STL, PLY, glTF, GLB (or drop a file on the page)', run: () => host.openImport() });
  items.push({ group: 'file', caption: 'Export' });
  for (const f of ['obj', 'stl', 'ply', 'glb'] as const) {
    const name = f.toUpperCase();
    items.push({ group: 'file', label: name, ariaLabel: `Export ${name}`, title: `Export the deformed model as ${name} (downloads <model>-deformed.${f})`, run: () => void host.exportAs(f) });
  }
  items.push({ group: 'file', label: 'Save lattice', title: 'Download the lattice as lattice.json (ffd deform reads it)', run: () => host.saveLattice() });
  items.push({ group: 'file', label: 'Save .prm', title: 'Download the lattice as PyGeM\'s lattice.prm (Bernstein, outside kept, a right-angled box)', run: () => host.saveLattice('prm') });
  items.push({ group: 'file', label: 'Load lattice…', title: 'Load a lattice .json or PyGeM .prm onto this model (one undo step)', run: () => host.openLoadLattice() });
  const undoKey = keyText('undo');
  items.push({
    group: 'file', label: 'New', title: `Start over with the teapot (one undo step: ${undoKey} brings your work back)`,
    run: () => {
      if (!host.hasEdits()) { void host.newDocument(); return; }
      void confirmDialog(dialogParent, {
        title: 'Start a new document?',
        text: `This replaces the model and the lattice with the default teapot. Undo (${undoKey}) brings your work back.`,
        confirm: 'New', cancel: 'Cancel',
      }).then((yes) => { if (yes) void host.newDocument(); });
    },
  });
  items.push({ group: 'history', label: 'Undo', ...titled('Undo', 'undo'), run: () => host.undo(), enabled: () => host.undoLabel() !== undefined });
  items.push({ group: 'history', label: 'Redo', ...titled('Redo', 'redo'), run: () => host.redo(), enabled: () => host.redoLabel() !== undefined });
  items.push({ group: 'select', label: 'Box', ariaLabel: 'Box select', ...titled('Box select: drag a rectangle on the canvas', 'boxSelect', '; Shift+drag adds'), run: () => host.setBoxMode(!host.boxMode()), active: () => host.boxMode() });
  items.push({ group: 'select', label: 'All', ariaLabel: 'Select all', ...titled('Select all control points', 'selectAll'), run: () => host.selectAll() });
  items.push({ group: 'select', label: 'None', ariaLabel: 'Select none', ...titled('Select none', 'selectNone', `; ${keyText('escape')} too`), run: () => host.selectNone() });
  const modes: [GizmoMode, string, KeyAction][] = [['translate', 'Move', 'gizmoTranslate'], ['rotate', 'Rotate', 'gizmoRotate'], ['scale', 'Scale', 'gizmoScale']];
  for (const [mode, label, action] of modes) {
    items.push({ group: 'transform', label, ...titled(`Gizmo: ${label.toLowerCase()} the selection`, action), run: () => host.setGizmoMode(mode), active: () => host.gizmoMode() === mode });
  }
  // F frames the selection, which is the lattice when nothing is selected
  items.push({ group: 'view', label: 'Frame', ariaLabel: 'Frame lattice', ...titled('Fit the view to the lattice', 'frameSelected', ' frames the selection; the lattice with none selected'), run: () => host.frame() });
  items.push({ group: 'view', label: '?', ariaLabel: 'Shortcuts', ...titled('Keyboard shortcuts', 'toggleHelp'), run: () => host.toggleHelp() });
  return items;
}

/** The default toolbar (editorToolbarItems). Returns the Toolbar so other features add their buttons with `toolbar.add({...})`. */
export function createEditorToolbar(element: HTMLElement, host: ToolbarHost, dialogParent: HTMLElement = document.body): Toolbar {
  const t = new Toolbar(element);
  for (const item of editorToolbarItems(host, dialogParent)) {
    if ('caption' in item) t.caption(item.group, item.caption);
    else t.add(item);
  }
  return t;
}
