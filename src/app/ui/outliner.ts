/** One row as the outliner shows it; `volume`: its enclosed volume now and its change from rest ("4.1888 (+0.56%)"; absent or '': none shown); `stack` (with several lattices): its lattices in order, and those it lacks. */
export interface OutlinerItem {
  id: string; name: string; visible: boolean; selected: boolean;
  stack?: readonly { id: string; name: string }[];
  unbound?: readonly { id: string; name: string }[];
  volume?: string;
}

/** What the outliner's controls do. */
export interface OutlinerHost {
  /** Click: this object alone; Ctrl/Shift+click (`extend`): toggles it in the selection. */
  selectObject(id: string, extend: boolean): void;
  setObjectVisible(id: string, visible: boolean): void;
  removeObject(id: string): void;
  /** The object's modifier stack: move a lattice up (-1) or down (+1), take it out, add one at the end. */
  moveInStack?(objectId: string, latticeId: string, by: -1 | 1): void;
  unbindLattice?(objectId: string, latticeId: string): void;
  bindLattice?(objectId: string, latticeId: string): void;
}

/**
 * The scene's objects as a list (Blender's outliner, flat): per row a visibility box, the name (click to
 * select, Ctrl/Shift+click to add or take off) and a remove button. Rows carry `data-object-id` and the
 * controls plain accessible names (tests find them by those).
 */
export class Outliner {
  readonly element: HTMLUListElement;
  private key = '';

  constructor(private readonly host: OutlinerHost) {
    const list = document.createElement('ul');
    list.className = 'lw-outliner';
    list.setAttribute('aria-label', 'Objects');
    this.element = list;
  }

  /** Redraws the rows when what they show changed. */
  refresh(items: readonly OutlinerItem[]): void {
    const key = JSON.stringify(items);
    if (key === this.key) return;
    this.key = key;
    const only = items.length === 1;
    this.element.replaceChildren(...items.map((item) => this.row(item, only)));
  }

  private row(item: OutlinerItem, only: boolean): HTMLLIElement {
    const li = document.createElement('li');
    li.dataset.objectId = item.id;
    if (item.selected) li.classList.add('selected');
    const eye = document.createElement('input');
    eye.type = 'checkbox';
    eye.checked = item.visible;
    eye.title = item.visible ? `Hide ${item.name}` : `Show ${item.name}`;
    eye.setAttribute('aria-label', `${item.name} visible`);
    eye.addEventListener('change', () => this.host.setObjectVisible(item.id, eye.checked));
    const name = document.createElement('button');
    name.type = 'button';
    name.className = 'lw-object-name';
    name.textContent = item.name;
    name.title = 'Select (Ctrl or Shift+click: add to or take off the selection); Re-fit fits the selected objects';
    name.setAttribute('aria-pressed', String(item.selected));
    name.addEventListener('click', (e) => this.host.selectObject(item.id, e.ctrlKey || e.metaKey || e.shiftKey));
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'lw-object-remove';
    remove.textContent = '×';
    remove.title = only ? 'The only object stays (import or pick a model to replace it)' : `Remove ${item.name} from the scene`;
    remove.setAttribute('aria-label', `Remove ${item.name}`);
    remove.disabled = only;
    remove.addEventListener('click', () => this.host.removeObject(item.id));
    li.append(eye, name);
    if (item.volume) {
      const volume = document.createElement('span');
      volume.className = 'lw-object-volume';
      volume.textContent = item.volume;
      volume.title = `${item.name}: enclosed volume (change from rest)`;
      li.append(volume);
    }
    li.append(remove);
    if (item.stack) li.append(this.stack(item));
    return li;
  }

  /** The object's stack (Blender's modifier stack, first applied on top): per lattice ↑ ↓ ×, then "+ lattice". */
  private stack(item: OutlinerItem): HTMLOListElement {
    const h = this.host;
    const list = document.createElement('ol');
    list.className = 'lw-stack';
    list.setAttribute('aria-label', `${item.name} lattice stack`);
    const stack = item.stack!;
    for (const [i, l] of stack.entries()) {
      const row = document.createElement('li');
      row.dataset.latticeId = l.id;
      const label = document.createElement('span');
      label.textContent = `${i + 1}. ${l.name}`;
      row.append(label,
        button('↑', `Move ${l.name} up in ${item.name}'s stack`, i === 0, () => h.moveInStack?.(item.id, l.id, -1)),
        button('↓', `Move ${l.name} down in ${item.name}'s stack`, i === stack.length - 1, () => h.moveInStack?.(item.id, l.id, 1)),
        button('×', `Unbind ${item.name} from ${l.name}`, false, () => h.unbindLattice?.(item.id, l.id)));
      list.append(row);
    }
    if (stack.length === 0) {
      const none = document.createElement('li');
      none.textContent = 'no lattice: at rest';
      list.append(none);
    }
    if (item.unbound && item.unbound.length > 0) {
      const add = document.createElement('select');
      add.setAttribute('aria-label', `Bind ${item.name} to a lattice`);
      add.title = 'Adds a lattice at the end of the stack (it deforms what the ones above made)';
      add.append(new Option('+ lattice', ''), ...item.unbound.map((l) => new Option(l.name, l.id)));
      add.addEventListener('change', () => { if (add.value) h.bindLattice?.(item.id, add.value); });
      const row = document.createElement('li');
      row.append(add);
      list.append(row);
    }
    return list;
  }
}

function button(text: string, label: string, disabled: boolean, click: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.title = label;
  b.setAttribute('aria-label', label);
  b.disabled = disabled;
  b.addEventListener('click', click);
  return b;
}
