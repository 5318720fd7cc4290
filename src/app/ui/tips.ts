import { keyText } from '../keyboard/keyNames.js';

/** Tooltips and one-line explanations for the panel and the toolbar: what each control does, in words (keys from the keymap). */
export const TIPS = {
  model: 'The model on screen. Imported files stay in this list (also after a reload) until you remove them.',
  addToScene: 'On: Import, a dropped file and a model picked here go into the scene beside its objects (all bound to the lattice). Off: they replace the scene. Hold Shift while dropping to add.',
  objectsNote: 'Every object is bound to the lattice; with several lattices each shows its stack (applied top to bottom: ↑ ↓ reorder, × unbinds, + adds). Click a name to select it (Ctrl/Shift+click for more): Re-fit and Add lattice fit the selected objects.',
  objectFormat: 'The file format Export selected writes (the toolbar\'s Export writes the whole scene)',
  exportSelected: 'Export each selected object alone, deformed, in the chosen format (an imported file in its own format keeps everything but the coordinates)',
  import: 'Import an OBJ, STL, PLY, glTF or GLB file (or drop one on the page)',
  remove: 'Take the imported model shown here off the list (and show the teapot)',
  subdivision: 'Loop subdivision of the model before it is bound to the lattice (0–3)',
  count: (l: string, w: string) => `Control points along the lattice's ${l} axis (world ${w} before any rotation); the shape is kept`,
  basesNote: 'Bernstein: each point pulls the whole model a little (global). B-spline: a point moves only the part near it, and more (local).',
  useBspline: 'Cubic B-splines on all three axes, with at least 6 points per axis so a point moves only its neighbourhood (the shape is kept; two undo steps)',
  basis: 'How control points blend: bernstein (global, smooth), bspline (local), linear (trilinear), catmull-rom (passes through the points)',
  outside: 'Vertices outside the lattice: keep = not deformed; extend = follow the lattice\'s outer cells; falloff = extend, fading to nothing at the falloff distance',
  falloffDistance: 'How far outside the box (world units) the deformation fades to nothing; the faint shell shows it while you drag',
  falloffCurve: 'How it fades: smooth (C¹, no crease at the box or the shell) or linear',
  reset: 'Put every control point back on the regular grid (the frame stays)',
  refit: 'Fit a new lattice around the selected objects, or the whole scene with none selected (counts and bases kept; the deformation is cleared)',
  oriented: 'Fit the lattice to the model\'s principal axes instead of the world axes',
  padding: 'Space between the model and the lattice, as a fraction of the model\'s size on every side (re-fits)',
  restEdit: 'Move, rotate or scale the whole lattice with the gizmo while the model stays put (3ds Max "Set Volume")',
  centre: 'Centre of the selected control points (world units). Type a value to move the selection there.',
  boxMode: `On: the next drag on the canvas draws a selection rectangle (key ${keyText('boxSelect')}; Shift+drag does it too)`,
  row: (l: string) => `Add every point on the lattice line along ${l} through each selected point`,
  plane: (l: string) => `Add every point with the same ${l} index as a selected point (a slab of the lattice)`,
  mirror: `Edits are mirrored onto the counterpart points across the lattice's middle plane (key ${keyText('toggleMirror')})`,
  mirrorShaped: `On a cylinder or sphere edits are mirrored across the plane through the axis and the θ = 0 spoke (θ ↔ −θ, same ring and layer; a partial span across its middle); points on the axis or a pole move alone (key ${keyText('toggleMirror')})`,
  mirrorAxis: 'The axis mirrored across (the lattice\'s own axis through its middle)',
  xray: 'Toggle a see-through model so points inside stay visible',
  volumeColors: 'Colour the model by volume change: blue shrinks, orange grows, red folds over',
  evalPoints: 'Show the lattice evaluated on a regular grid of points (how space is bent)',
  evalSpans: 'Intervals per axis of the evaluation-point grid: 16 draws 17×17×17 points',
  restGhost: 'Show the undeformed lattice as a ghost',
  shape: 'Re-fit the lattice around the model as a box, a cylinder or a sphere (counts per axis: i radial, j around, k height or pole to pole; the deformation is cleared)',
  frame: `Fit the view to the lattice (${keyText('frameSelected')} frames the selection; the lattice with none selected)`,
} as const;

/**
 * The Selection folder's row and plane buttons by lattice shape: on a cylinder or sphere the index axes
 * are (radial, around, height or polar), so a row is a spoke, a ring or a vertical line / meridian and a
 * plane a shell, a wedge or a layer / cone. A box keeps the i/j/k words (browser tests click them by text).
 */
export function rowPlaneLabels(kind: 'box' | 'cylinder' | 'sphere'): { row: [string, string][]; plane: [string, string][] } {
  const l = ['i', 'j', 'k'];
  if (kind === 'box') {
    return { row: l.map((a) => [`Select row along ${a}`, TIPS.row(a)]), plane: l.map((a) => [`Select plane ${a}`, TIPS.plane(a)]) };
  }
  const third = kind === 'cylinder' ? ['vertical line', 'layer', 'height'] : ['meridian', 'cone', 'polar angle'];
  const rows = ['spoke', 'ring', third[0]!], planes = ['shell', 'wedge', third[1]!];
  const what = ['radius', 'angle', third[2]!];
  return {
    row: rows.map((r, a) => [`Select ${r} (${l[a]})`, `Add the ${r} (the lattice line along ${l[a]}) through each selected point`]),
    plane: planes.map((r, a) => [`Select ${r} (${l[a]})`, `Add every point at the same ${what[a]} (${l[a]} index) as a selected point`]),
  };
}
