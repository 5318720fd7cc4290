/**
 * The toolbar across the top of the page (Blender's header, Maya's shelf): the frequent actions as
 * buttons, in groups. Other features add a button with one line:
 *
 *   toolbar.add({ group: 'transform', label: 'Local', title: 'Gizmo in lattice axes', run: () => ..., active: () => ... });
 *
 * `active` makes it a toggle (aria-pressed), `enabled` greys it out; `refresh()` re-reads both. Labels go
 * through textContent only. Groups appear in the order first used; a group is a <div role="group">.
 */
export interface ToolbarButton {
  /** Group name (also its aria-label): 'file', 'history', 'select', 'transform', 'view', ... */
  group: string;
  /** Visible text (also the accessible name unless `ariaLabel` is given). */
  label: string;
  /** Tooltip: what it does, and its key. */
  title: string;
  run(): void;
  /** For toggles and modes: whether it is on now. */
  active?(): boolean;
  enabled?(): boolean;
  /** Accessible name when the visible label is short ("OBJ" -> "Export OBJ"). */
  ariaLabel?: string;
}

export class Toolbar {
  readonly element: HTMLElement;
  private readonly groups = new Map<string, HTMLElement>();
  private readonly buttons: { spec: ToolbarButton; el: HTMLButtonElement }[] = [];

  constructor(element: HTMLElement) {
    this.element = element;
    element.setAttribute('role', 'toolbar');
    if (!element.getAttribute('aria-label')) element.setAttribute('aria-label', 'Frequent actions');
  }

  /** Adds a button at the end of its group; returns it (for tests and extra styling). */
  add(spec: ToolbarButton): HTMLButtonElement {
    const el = document.createElement('button');
    el.type = 'button';
    el.textContent = spec.label;
    el.title = spec.title;
    if (spec.ariaLabel) el.setAttribute('aria-label', spec.ariaLabel);
    el.dataset.group = spec.group;
    // the toolbar never keeps focus: keys go on reaching the shortcuts (and Space does not re-press it)
    el.addEventListener('mousedown', (e) => e.preventDefault());
    el.addEventListener('click', () => {
      spec.run();
      this.refresh();
    });
    this.group(spec.group).appendChild(el);
    this.buttons.push({ spec, el });
    this.refreshOne(spec, el);
    return el;
  }

  /** A short caption inside a group ("Export"), not a button. */
  caption(group: string, text: string): void {
    const span = document.createElement('span');
    span.className = 'caption';
    span.textContent = text;
    this.group(group).appendChild(span);
  }

  refresh(): void {
    for (const { spec, el } of this.buttons) this.refreshOne(spec, el);
  }

  private refreshOne(spec: ToolbarButton, el: HTMLButtonElement): void {
    if (spec.active) el.setAttribute('aria-pressed', String(spec.active()));
    el.disabled = spec.enabled ? !spec.enabled() : false;
  }

  private group(name: string): HTMLElement {
    let g = this.groups.get(name);
    if (!g) {
      g = document.createElement('div');
      g.className = 'group';
      g.setAttribute('role', 'group');
      g.setAttribute('aria-label', name);
      this.element.appendChild(g);
      this.groups.set(name, g);
    }
    return g;
  }
}
