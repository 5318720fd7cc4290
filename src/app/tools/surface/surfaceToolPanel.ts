import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import { PRESERVE_EVERY_STEP_LIMIT } from '../../volume/volumePreserver.js';
import type { FreeSetKind } from './surfaceTool.js';
import type { SurfacePanelHost } from './surfaceToolRoom.js';

const FREE_LABELS: Record<string, FreeSetKind> = {
  'whole lattice': 'all', 'nearby cells': 'cells', 'falloff radius': 'falloff',
};

/**
 * The panel's "Surface" folder: the surface tool on/off, the free set (whole lattice / nearby cells k /
 * proportional falloff radius), preserve volume and clear pins; `labels.surfaceTool` is the switch's name
 * with its key (the panel reads it off the keymap). Returns its refresh.
 */
export function addSurfaceFolder(gui: GUI, host: SurfacePanelHost, labels: { surfaceTool: string }): () => void {
  const s = host.settings;
  const p = {
    surfaceTool: host.surfaceMode,
    free: labelOf(s.free), cells: s.cells, radius: s.radius, preserve: s.preserveVolume,
  };
  const f = gui.addFolder('Surface');
  f.add(p, 'surfaceTool').name(labels.surfaceTool).onChange((v: boolean) => host.setSurfaceMode(v));
  f.add(p, 'free', Object.keys(FREE_LABELS)).name('free set').onChange((v: string) => host.setSurfaceSettings({ free: FREE_LABELS[v] ?? 'all' }));
  const cells = f.add(p, 'cells', 0, 4, 1).name('cells k').onFinishChange((v: number) => host.setSurfaceSettings({ cells: v }));
  const radius = f.add(p, 'radius', 0.05, 2, 0.05).name('radius (× lattice)').onFinishChange((v: number) => host.setSurfaceSettings({ radius: v }));
  const preserve: Controller = f.add(p, 'preserve').name('preserve volume').onChange((v: boolean) => host.setSurfaceSettings({ preserveVolume: v }));
  preserve.domElement.title = `Every drag step up to ${PRESERVE_EVERY_STEP_LIMIT.toLocaleString('en-US')} vertices; above that once, when the drag ends (a correction costs ~650 ms at 1M)`;
  const clear = f.add({ clear: () => host.clearPins() }, 'clear').name('Clear pins');
  return () => {
    const now = host.settings;
    Object.assign(p, { surfaceTool: host.surfaceMode, free: labelOf(now.free), cells: now.cells, radius: now.radius, preserve: now.preserveVolume });
    cells.show(now.free === 'cells');
    radius.show(now.free === 'falloff');
    preserve.disable(!host.closed);
    clear.name(host.pinCount > 0 ? `Clear pins (${host.pinCount})` : 'Clear pins').disable(host.pinCount === 0);
  };
}

function labelOf(kind: FreeSetKind): string {
  return Object.keys(FREE_LABELS).find((k) => FREE_LABELS[k] === kind) ?? 'whole lattice';
}
