import type { TransformTools } from '../tools/transform/transformTools.js';
import type { SurfaceRoom } from '../tools/surface/surfaceToolRoom.js';
import type { SurfaceTool } from '../tools/surface/surfaceTool.js';
import type { ShortcutTarget } from './keyboard.js';
import type { TimelineKeyAction } from './keymap.js';

/** What the keyboard's target needs: the editor actions the panel and toolbar share, and the rooms it drives. */
export interface EditorShortcutHost
  extends Pick<ShortcutTarget, 'undo' | 'redo' | 'toggleHelp' | 'selectAll' | 'selectNone' | 'setGizmoMode' | 'frame'> {
  /** B-key box mode (the next plain drag draws a rectangle). */
  boxMode: boolean;
  mirror(): boolean;
  setMirror(on: boolean): void;
  /** Modal G/R/S start only once a model is in and not while the rest lattice is being edited. */
  canStartModal(): boolean;
  /** The `?` overlay (overlays/help.ts), described here: overlays already read the keymap. */
  readonly help: { readonly visible: boolean; hide(): void };
  readonly message: { show(text: string): void };
  readonly surface: Pick<SurfaceRoom, 'toggle'> & { readonly tool: Pick<SurfaceTool, 'cancel' | 'pinHovered'> };
  readonly transforms: Pick<TransformTools, 'startModal' | 'toggleProportional' | 'setLock' | 'viewFrom' | 'toggleOrthographic' | 'frameSelected'>;
  readonly animation: { key(action: TimelineKeyAction): void };
}

/** The editor's ShortcutTarget: the shared actions as they are, the keyboard-only ones spelled out here. */
export function editorShortcuts(h: EditorShortcutHost): ShortcutTarget {
  return {
    undo: () => h.undo(), redo: () => h.redo(), toggleHelp: () => h.toggleHelp(),
    selectAll: () => h.selectAll(), selectNone: () => h.selectNone(),
    setGizmoMode: (mode) => h.setGizmoMode(mode), frame: () => h.frame(),
    startBoxSelect: () => {
      h.boxMode = true;
      h.message.show('Box select: drag a rectangle (Escape leaves)');
    },
    escape: () => {
      if (h.surface.tool.cancel()) return;
      if (h.help.visible) h.help.hide();
      else if (h.boxMode) h.boxMode = false;
      else h.selectNone();
    },
    toggleSurfaceTool: () => h.surface.toggle(),
    pinHovered: () => h.surface.tool.pinHovered(),
    toggleMirror: () => {
      h.setMirror(!h.mirror());
      h.message.show(`Mirror ${h.mirror() ? 'on' : 'off'}`);
    },
    startModal: (kind) => { if (h.canStartModal()) h.transforms.startModal(kind); },
    toggleProportional: () => h.transforms.toggleProportional(),
    toggleLock: (axis) => h.transforms.setLock(axis),
    viewFrom: (view) => h.transforms.viewFrom(view),
    toggleOrthographic: () => h.transforms.toggleOrthographic(),
    frameSelected: () => h.transforms.frameSelected(),
    timelineKey: (action) => h.animation.key(action),
  };
}
