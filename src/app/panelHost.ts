import type { Editor } from './editor.js';
import { useLocalBasis } from './session/localBasis.js';
import { centroid } from './shared/latticeEdits.js';
import { transformPanelHost } from './tools/transform/transformPanelHost.js';
import type { PanelHost, PanelState } from './ui/panel.js';
import type { OutlinerItem } from './ui/outliner.js';
import { withVolumes } from './volume/objectVolumes.js';

/** The outliner's rows with each object's stack, once the scene has more than one lattice. */
function stackRows(editor: Editor, rows: readonly OutlinerItem[]): OutlinerItem[] {
  const set = editor.bound.lattices;
  const all = set.list();
  if (all.length === 1) return [...rows];
  return rows.map((r) => {
    const ids = set.stackOf(r.id);
    return { ...r, stack: ids.map((id) => ({ id, name: all.find((l) => l.id === id)?.name ?? id })), unbound: all.filter((l) => !ids.includes(l.id)).map(({ id, name }) => ({ id, name })) };
  });
}

/** The panel's host, built from the rooms: what the panel shows (state) and what its controls do. */
export function createPanelHost(editor: Editor): PanelHost {
  const { session, structure, events } = editor;
  const lattice = () => editor.bound.latticeOrNull;
  // the shell stays a moment after the slider is let go, then fades out of the view
  const showShellAWhile = (distance: number | undefined) => {
    const l = lattice();
    if (l?.falloff) editor.helpers.shell.show(l, distance ?? l.falloff.distance, 700);
    events.emit('renderRequested');
  };
  return {
    state: (): PanelState => {
      const model = editor.model;
      const l = lattice();
      return {
        model: model ? { entry: model.ref.name, imported: model.ref.kind === 'file', subdivision: model.subdivision } : null,
        importedModels: editor.importedModels.names,
        objects: stackRows(editor, withVolumes(session.objects.rows(), editor.surface.readout.numbers)), lattices: editor.bound.lattices.list(), addToScene: session.addToScene,
        lattice: l,
        selectionCentroid: l ? centroid(l, editor.selection.toArray()) : null,
        fit: editor.fit, restEdit: editor.gizmos.rest.active, boxMode: editor.picking.boxMode, view: editor.view,
        backend: editor.backend.name === 'gpu' ? 'gpu' : 'cpu',
      };
    },
    pickModel: (entry) => session.pickModel(entry),
    setAddToScene: (on) => { session.addToScene = on; events.emit('changed'); },
    selectObject: (id, extend) => session.objects.select(id, extend),
    setObjectVisible: (id, visible) => session.objects.setVisible(id, visible),
    removeObject: (id) => void session.objects.remove(id),
    addLattice: () => void editor.stacks.add(),
    activateLattice: (id) => void editor.stacks.activate(id),
    deleteLattice: (id) => void editor.stacks.remove(id),
    moveInStack: (o, l, by) => void editor.stacks.move(o, l, by),
    unbindLattice: (o, l) => void editor.stacks.unbind(o, l),
    bindLattice: (o, l) => void editor.stacks.bind(o, l),
    exportSelected: (format) => void editor.files.exportSelected(format),
    removeImportedModel: (entry) => session.removeImportedModel(entry),
    setSubdivision: (level) => void session.setSubdivision(level),
    setCounts: (counts) => structure.setCounts(counts),
    setShape: (kind) => void structure.setShape(kind),
    setBasis: (axis, basis) => structure.setBasis(axis, basis),
    useLocalBasis: () => useLocalBasis(structure, () => editor.lattice.counts),
    setOutside: (outside) => structure.setOutside(outside),
    setFalloff: (changes) => { structure.setFalloff(changes); showShellAWhile(changes.distance); },
    previewFalloff: (distance) => { const l = lattice(); if (l) editor.helpers.shell.show(l, distance); events.emit('renderRequested'); },
    resetLattice: () => structure.reset(),
    refit: (fit = {}) => void structure.refit(fit),
    setRestEdit: (on) => editor.gizmos.rest.setActive(on),
    setSelectionCentroid: (target) => editor.points.moveCentroidTo(editor.selection.toArray(), target),
    setBoxMode: (on) => { editor.picking.boxMode = on; },
    selectRowOrPlane: (kind, axis) => editor.picking.selectRowOrPlane(kind, axis),
    setView: (changes) => editor.viewStyle.set(changes),
    frame: () => editor.framing.frame(),
    toggleHelp: () => editor.overlays.help.toggle(),
    surface: editor.surface,
    paint: editor.paint,
    transformPanel: () => transformPanelHost(editor.transforms, lattice, () => editor.selection.size > 0, () => {
      events.emit('renderRequested');
      events.emit('changed'); // the gizmo follows a new pivot or orientation
      events.emit('settingsChanged'); // a tool setting: autosaved
    }),
    setBackend: (name) => void editor.backends.switchTo(name),
  };
}
