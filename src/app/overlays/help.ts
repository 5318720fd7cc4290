export const SHORTCUTS: readonly [string, string][] = [
  ['Click a point', 'select it (Shift+click: add/remove)'],
  ['Hover a point', 'dots show the vertices it moves (yellow = most)'],
  ['Drag a point', 'move the selection in the view plane'],
  ['Shift+drag / B then drag', 'box select (Shift adds to the selection)'],
  ['Left drag empty space', 'orbit · right drag: pan · wheel: zoom'],
  ['G / R / S', 'grab / rotate / scale the selection with the mouse (Enter or click: done; Esc or right-click: cancel)'],
  ['  then X / Y / Z', 'constrain to the axis (again: lattice axis); Shift+X/Y/Z: the plane'],
  ['  then a number', 'exact amount (- and Backspace; grab in units, rotate in degrees, scale factor); Ctrl: snap'],
  ['O', 'proportional editing on/off (wheel or [ / ] changes the radius during a transform)'],
  ['W / E / T', 'gizmo: move / rotate / scale'],
  ['Alt+X / Y / Z', 'lock / unlock that axis of the selected points'],
  ['Shift+right-click', 'place the 3D cursor (on a point, the model or the view plane)'],
  ['Numpad 1 / 3 / 7', 'front / right / top view (Ctrl: back / left / bottom)'],
  ['Numpad 5', 'orthographic / perspective'],
  ['F or Numpad .', 'frame the selection (the lattice with none)'],
  ['A', 'select all'],
  ['Alt+A or Escape', 'select none'],
  ['M', 'mirror on/off'],
  ['D', 'surface tool: drag the model itself (Esc cancels a drag)'],
  ['Alt+click or P', 'surface tool: pin the point under the cursor (Alt+click a pin removes it)'],
  ['Space', 'timeline: play / pause (loops first key → last)'],
  ['← / →', 'timeline: one frame back / on'],
  ['K or I', 'timeline: key the lattice at the playhead'],
  ['Alt+K or Delete', 'timeline: delete the selected key'],
  ['Ctrl+Z', 'undo'],
  ['Ctrl+Shift+Z or Ctrl+Y', 'redo'],
  ['?', 'this help'],
];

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
    const table = document.createElement('table');
    for (const [key, what] of SHORTCUTS) {
      const tr = document.createElement('tr');
      const a = document.createElement('td');
      a.textContent = key;
      const b = document.createElement('td');
      b.textContent = what;
      tr.append(a, b);
      table.appendChild(tr);
    }
    el.appendChild(table);
    const p = document.createElement('p');
    p.textContent = 'Press ? or Escape to close.';
    el.appendChild(p);
    el.addEventListener('click', () => this.hide());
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
