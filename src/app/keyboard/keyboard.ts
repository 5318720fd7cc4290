import type { GizmoMode } from '../tools/gizmo/gizmo.js';
import type { ModalKind } from '../tools/modal/modalState.js';
import type { ViewName } from '../viewport/views.js';
import { keyBinding, type KeyAction, type TimelineKeyAction } from './keymap.js';

/** The editor commands the shortcuts drive. */
export interface ShortcutTarget {
  undo(): void;
  redo(): void;
  toggleHelp(): void;
  /** Closes the help, else leaves box mode, else clears the selection. */
  escape(): void;
  selectAll(): void;
  selectNone(): void;
  setGizmoMode(mode: GizmoMode): void;
  startBoxSelect(): void;
  toggleMirror(): void;
  frame(): void;
  toggleSurfaceTool(): void;
  pinHovered(): void;
  /** Frames the selection (the lattice with none selected). */
  frameSelected(): void;
  startModal(kind: ModalKind): void;
  toggleProportional(): void;
  toggleLock(axis: 0 | 1 | 2): void;
  viewFrom(view: ViewName): void;
  toggleOrthographic(): void;
  timelineKey(action: TimelineKeyAction): void;
}

/** One command per key action. */
function shortcutCommands(t: ShortcutTarget): Record<KeyAction, () => void> {
  return {
    undo: () => t.undo(), redo: () => t.redo(), toggleHelp: () => t.toggleHelp(), escape: () => t.escape(),
    selectAll: () => t.selectAll(), selectNone: () => t.selectNone(),
    gizmoTranslate: () => t.setGizmoMode('translate'), gizmoRotate: () => t.setGizmoMode('rotate'),
    gizmoScale: () => t.setGizmoMode('scale'), boxSelect: () => t.startBoxSelect(),
    toggleMirror: () => t.toggleMirror(), frame: () => t.frame(), frameSelected: () => t.frameSelected(),
    modalGrab: () => t.startModal('grab'), modalRotate: () => t.startModal('rotate'), modalScale: () => t.startModal('scale'),
    toggleProportional: () => t.toggleProportional(),
    lockX: () => t.toggleLock(0), lockY: () => t.toggleLock(1), lockZ: () => t.toggleLock(2),
    viewFront: () => t.viewFrom('front'), viewBack: () => t.viewFrom('back'), viewRight: () => t.viewFrom('right'),
    viewLeft: () => t.viewFrom('left'), viewTop: () => t.viewFrom('top'), viewBottom: () => t.viewFrom('bottom'),
    toggleOrtho: () => t.toggleOrthographic(),
    toggleSurfaceTool: () => t.toggleSurfaceTool(), pinHovered: () => t.pinHovered(),
    playPause: () => t.timelineKey('playPause'), stepBack: () => t.timelineKey('stepBack'),
    stepForward: () => t.timelineKey('stepForward'), setKey: () => t.timelineKey('setKey'),
    deleteKey: () => t.timelineKey('deleteKey'),
  };
}

/**
 * Listens for the editor's shortcuts on `target` (the window) and calls the host. Capture phase: lil-gui
 * stops keydown propagation inside the panel, and shortcuts should still work after clicking a panel
 * button (text fields are left alone by the keymap).
 */
export class KeyboardShortcuts {
  private readonly target: EventTarget;
  private readonly listener: (e: Event) => void;

  constructor(target: EventTarget, commands: ShortcutTarget) {
    const host = shortcutCommands(commands);
    this.target = target;
    this.listener = (e) => {
      const ke = e as KeyboardEvent;
      // a modal dialog (the "New" confirmation) owns the keys: nothing changes behind it
      if ((ke.target as Element | null)?.closest?.('dialog[open]')) return;
      const binding = keyBinding({
        key: ke.key, code: ke.code, ctrlKey: ke.ctrlKey, metaKey: ke.metaKey, shiftKey: ke.shiftKey, altKey: ke.altKey,
        target: ke.target as HTMLInputElement | null,
      });
      if (!binding) return;
      if (binding.preventDefault) e.preventDefault();
      host[binding.action]();
    };
    target.addEventListener('keydown', this.listener, true);
  }

  dispose(): void {
    this.target.removeEventListener('keydown', this.listener, true);
  }
}
