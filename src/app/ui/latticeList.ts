/** One lattice as the list shows it. */
export interface LatticeItem { id: string; name: string; active: boolean }

/** What the lattice list's controls do. */
export interface LatticeListHost {
  /** A new lattice fitted to the selected objects (none: the scene), bound to them, made active. */
  addLattice(): void;
  /** Makes this lattice the one the tools edit. */
  activateLattice(id: string): void;
  deleteLattice(id: string): void;
}

/**
 * The scene's lattices (Blender's lattice objects): per row the name (click: make it active, its control
 * points are what the tools edit; the others are drawn faintly) and delete; "Add lattice" below. Names
 * and controls have plain accessible names (tests find them by those).
 */
export class LatticeList {
  readonly element: HTMLDivElement;
  private readonly list: HTMLUListElement;
  private key = '';

  constructor(private readonly host: LatticeListHost) {
    this.element = document.createElement('div');
    this.element.className = 'lw-lattices';
    this.list = document.createElement('ul');
    this.list.className = 'lw-lattice-list';
    this.list.setAttribute('aria-label', 'Lattices');
    const add = document.createElement('button');
    add.type = 'button';
    add.className = 'lw-add-lattice';
    add.textContent = 'Add lattice';
    add.title = 'A new lattice fitted to the objects selected in the outliner (none: the scene), added to their stacks, made active';
    add.addEventListener('click', () => host.addLattice());
    this.element.append(this.list, add);
  }

  refresh(items: readonly LatticeItem[]): void {
    const key = JSON.stringify(items);
    if (key === this.key) return;
    this.key = key;
    this.list.replaceChildren(...items.map((item) => {
      const li = document.createElement('li');
      li.dataset.latticeId = item.id;
      if (item.active) li.classList.add('selected');
      const name = document.createElement('button');
      name.type = 'button';
      name.className = 'lw-object-name';
      name.textContent = item.name;
      name.title = item.active ? 'The active lattice: the tools edit its control points' : `Make ${item.name} active (edit its control points)`;
      name.setAttribute('aria-pressed', String(item.active));
      name.addEventListener('click', () => this.host.activateLattice(item.id));
      const remove = document.createElement('button');
      remove.type = 'button';
      remove.className = 'lw-object-remove';
      remove.textContent = '×';
      remove.title = items.length === 1 ? 'The only lattice stays' : `Delete ${item.name} (the stacks drop it)`;
      remove.setAttribute('aria-label', `Delete ${item.name}`);
      remove.disabled = items.length === 1;
      remove.addEventListener('click', () => this.host.deleteLattice(item.id));
      li.append(name, remove);
      return li;
    }));
  }
}
