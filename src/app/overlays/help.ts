import type { KeyAction } from '../keyboard/keymap.js';
import { keyGroup, keyText } from '../keyboard/keyNames.js';

/**
 * One line of the `?` overlay. Its keys come from the keymap (`actions`: parallel ones read "G / R / S";
 * with `alternatives`, "Alt+A or Escape"), so they are the keys that do it today. `gesture` is what no
 * keymap entry holds: a mouse gesture, or a key inside a running transform (modalState.ts reads those).
 */
export interface HelpEntry {
  readonly actions?: readonly KeyAction[];
  readonly alternatives?: boolean;
  readonly gesture?: string;
  readonly what: string;
}

export const SHORTCUTS: readonly HelpEntry[] = [
  { gesture: 'Click a point', what: 'select it (Shift+click: add/remove)' },
  { gesture: 'Hover a point', what: 'dots show the vertices it moves (yellow = most)' },
  { gesture: 'Drag a point', what: 'move the selection in the view plane' },
  { gesture: 'Shift+drag', actions: ['boxSelect'], what: 'box select (after the key, a plain drag; Shift adds to the selection)' },
  { gesture: 'Left drag empty space', what: 'orbit · right drag: pan · wheel: zoom' },
  { actions: ['modalGrab', 'modalRotate', 'modalScale'], what: 'grab / rotate / scale the selection with the mouse (Enter or click: done; Esc or right-click: cancel)' },
  { gesture: '  then X / Y / Z', what: 'constrain to the axis (again: lattice axis); Shift+X/Y/Z: the plane' },
  { gesture: '  then a number', what: 'exact amount (- and Backspace; grab in units, rotate in degrees, scale factor); Ctrl: snap' },
  { actions: ['toggleProportional'], what: 'proportional editing on/off (wheel or [ / ] changes the radius during a transform)' },
  { actions: ['gizmoTranslate', 'gizmoRotate', 'gizmoScale'], what: 'gizmo: move / rotate / scale' },
  { actions: ['lockX', 'lockY', 'lockZ'], what: 'lock / unlock that axis of the selected points' },
  { gesture: 'Shift+right-click', what: 'place the 3D cursor (on a point, the model or the view plane)' },
  { actions: ['viewFront', 'viewRight', 'viewTop'], what: 'front / right / top view' },
  { actions: ['viewBack', 'viewLeft', 'viewBottom'], what: 'back / left / bottom view' },
  { actions: ['toggleOrtho'], what: 'orthographic / perspective' },
  { actions: ['frameSelected'], what: 'frame the selection (the lattice with none)' },
  { actions: ['selectAll'], what: 'select all' },
  { actions: ['selectNone', 'escape'], alternatives: true, what: 'select none (Escape first closes this help or leaves box mode)' },
  { actions: ['toggleMirror'], what: 'mirror on/off' },
  { actions: ['toggleSurfaceTool'], what: 'surface tool: drag the model itself (Esc cancels a drag)' },
  { gesture: 'Alt+click', actions: ['pinHovered'], what: 'surface tool: pin the point under the cursor (Alt+click a pin removes it)' },
  { actions: ['playPause'], what: 'timeline: play / pause (loops first key → last)' },
  { actions: ['stepBack', 'stepForward'], what: 'timeline: one frame back / on' },
  { actions: ['setKey'], what: 'timeline: key the lattice at the playhead' },
  { actions: ['deleteKey'], what: 'timeline: delete the selected key' },
  { actions: ['undo'], what: 'undo' },
  { actions: ['redo'], what: 'redo' },
  { actions: ['toggleHelp'], what: 'this help' },
];

/** The keys column of an entry: the gesture, then the keymap's keys for its actions. */
export function helpKeys(entry: HelpEntry): string {
  const actions = entry.actions ?? [];
  const keys = entry.alternatives ? actions.map(keyText).join(' or ') : keyGroup(actions);
  return [entry.gesture, keys].filter((k) => k).join(' or ');
}

/** The `?` overlay listing shortcuts. Built with DOM nodes and textContent. */
export class HelpOverlay {
  readonly element: HTMLElement;

  constructor(parent: HTMLElement) {
    const el = document.createElement('div');
    el.id = 'help';
    el.hidden = true;
    el.setAttribute('role', 'dialog');
    el.setAttribute('aria-label', 'Keyboard shortcuts');
    const h = document.createElement('h2');
    h.textContent = 'Shortcuts';
    el.appendChild(h);
    // entries flow into as many columns as the width allows; the list scrolls inside the window when taller
    const list = document.createElement('div');
    list.className = 'help-entries';
    for (const entry of SHORTCUTS) {
      const row = document.createElement('div');
      row.className = 'help-entry';
      const a = document.createElement('span');
      a.className = 'help-keys';
      a.textContent = helpKeys(entry);
      const b = document.createElement('span');
      b.textContent = entry.what;
      row.append(a, b);
      list.appendChild(row);
    }
    el.appendChild(list);
    const p = document.createElement('p');
    p.textContent = 'Press ? or Escape to close.';
    el.appendChild(p);
    // a click closes it, except one on its scrollbar (past the content box) while scrolling the list
    el.addEventListener('click', (e) => { if (e.offsetX <= el.clientWidth) this.hide(); });
    parent.appendChild(el);
    this.element = el;
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  toggle(): void {
    this.element.hidden = !this.element.hidden;
  }

  hide(): void {
    this.element.hidden = true;
  }

  dispose(): void {
    this.element.remove();
  }
}
