import { poseAt, stringifyLattice } from '../core/index.js';
import { restPositionsOf } from './scene/sceneObjects.js';
import type { Editor } from './editor.js';
import type { BrushSettings } from './tools/paint/brush.js';
import { projectPoints } from './viewport/project.js';

declare global {
  interface Window {
    __latticework?: LatticeworkHook;
  }
}

/**
 * `window.__latticework`: a small, stable surface for browser tests, the benchmark and developers. Not in
 * the production bundle's main chunk: main.ts imports this module only when the page URL has `?testHook`.
 */
export interface LatticeworkHook {
  ready: boolean;
  controlPointCount(): number;
  controlPoint(i: number): [number, number, number];
  controlPointToScreen(i: number): [number, number];
  selection(): number[];
  deformedPositions(): number[];
  /**
   * What a reader (hover, export) sees of the model now: the deformer's vertex count, how many deformed
   * positions it reads back, and the vertices the scene's meshes hold (one consistent model: all equal).
   */
  modelReadCheck(): { vertices: number; positions: number; scene: number };
  expectedPositions(): number[];
  latticeJson(): string;
  modelInfo(): { name: string; vertices: number; meshes: number };
  stats(): { lastUpdateMs: number; vertices: number };
  setModel(name: string, options?: { detail?: number; add?: boolean }): Promise<void>;
  /** Adds `count` built-ins `name` (of `detail`) to the scene in one step, side by side. */
  addObjects(name: string, count: number, detail?: number): Promise<void>;
  /** Re-fits the lattice to the whole scene (no object selected) and frames it, as the panel's Re-fit and Frame. */
  refitScene(): Promise<void>;
  /** The scene's lattices (JSON), the active one, and per object its stack, rest and deformed root-space positions. */
  latticeStacks(): { active: string; lattices: { id: string; name: string; json: string }[]; objects: { id: string; stack: string[]; rest: number[]; deformed: number[] }[] };
  /** The scene's objects as the outliner lists them, with each one's vertex count and deformed root-space bounds. */
  sceneObjects(): { id: string; name: string; visible: boolean; selected: boolean; vertices: number; bounds: number[] }[];
  moveControlPoints(indices: number[], delta: [number, number, number]): number;
  /** Editor chrome state the layout/persistence tests read. */
  ui(): { boxMode: boolean; hover: number; influenceDots: number; undoLabel: string | undefined; redoLabel: string | undefined;
    gridY: number; modelMinY: number; latticeMinY: number; camera: { position: number[]; target: number[] }; importedModels: string[] };
  /** Camera pose: position, orbit target, unit view direction, whether orthographic. */
  camera(): { position: number[]; target: number[]; direction: number[]; orthographic: boolean };
  /** The axis locks as saved in the document ('' for none), and the 3D cursor. */
  locks(): string;
  cursor(): [number, number, number];
  undoLabel(): string | undefined;
  /** The deformation backend in use ('gpu' / 'cpu') and switching it (as the panel's `backend`). */
  backend(): string;
  setBackend(name: 'cpu' | 'gpu'): Promise<void>;
  /** Main-thread ms of the last drawn frame: bringing edits in (beforeFrame) and renderer.render. */
  frameTiming(): { beforeFrameMs: number; renderMs: number; drawCalls: number; frames: number };
  /** Handles of the gizmo's current mode drawn now (none during a drag). */
  gizmoHandles(): number;
  /** The constraint axes a gizmo drag draws in the gizmo's place ('Y', 'XY'; '' when none). */
  dragAxes(): string;
  /** The GPU backend's CPU-shape evaluations so far (the core's, on the page or on workers). */
  cpuShapeEvaluations(): number;
  /** Brings the CPU shape up to date (what an export does first; the GPU backend evaluates on the CPU here). Returns ms. */
  settle(): number;
  /** The timeline (browser tests drive it with the mouse and keys; this only reads). */
  timeline: TimelineProbe;
  /** The surface tool (test/browser/surfaceTool.test.ts). */
  surface(): SurfaceInfo;
  /** A world (= model root) point in page px. */
  worldToScreen(p: [number, number, number]): [number, number];
  /** Weight painting (test/browser/weightPaint.test.ts): the model's weights (null: none) and the tool. */
  paint(options?: { values?: boolean }): PaintInfo;
  /** Whether the outside falloff's shell is drawn, and its corners' extent (min xyz, max xyz). */
  falloffShell(): { visible: boolean; box: number[] };
  /** Paint mode on/off and brush settings, as the panel sets them. */
  setPaint(on: boolean, brush?: Partial<BrushSettings>): void;
}

export interface PaintInfo {
  mode: boolean;
  /** null also when asked without values. */
  weights: number[] | null;
  strength: number;
  invert: boolean;
  brush: BrushSettings;
  lastDabMs: number;
  lastStrokeEndMs: number;
  /** The weights of the document on screen (null: none), as undo and the autosave hold them. */
  documentWeights: number[] | null;
}

export interface SurfaceInfo {
  mode: boolean;
  hoverMarker: boolean;
  hover: { rest: number[]; deformed: number[] } | null;
  /** Flat rest xyz per pin, and where the live lattice puts them. */
  pins: number[];
  pinsDeformed: number[];
  lastDrag: { rest: number[]; target: number[]; solved: number[] } | null;
  /** The volume readout computed now. */
  volume: { volume: number; restVolume: number; closed: boolean; latticeRatio: number; objects?: { id: string; volume: number; restVolume: number; closed: boolean }[] } | null;
  statsText: string;
}

export interface TimelineProbe {
  keyTimes(): number[];
  time(): number;
  playing(): boolean;
  interpolation(): string;
  /** The live lattice's control points, flat xyz. */
  latticePoints(): number[];
  /** The core's poseAt(animation, t) control points, flat xyz (empty without an animation). */
  poseAt(t: number): number[];
  /** Page x of time t on the track, and the track's middle y. */
  trackPoint(t: number): [number, number];
  onionVisible(): number;
  documentHasAnimation(): boolean;
  /** Loads GLB bytes with three's GLTFLoader: morph targets per mesh, animations and their tracks. */
  gltfInfo(bytes: number[]): Promise<{ meshes: number; morphTargets: number[]; targetNames: string[]; animations: { name: string; tracks: number; duration: number }[] }>;
}

/** Puts the hook on `window.__latticework`. */
export function installTestHook(editor: Editor): LatticeworkHook {
  const hook = createTestHook(editor);
  window.__latticework = hook;
  return hook;
}

function createTestHook(editor: Editor): LatticeworkHook {
  return {
    get ready() {
      return editor.ready && !!editor.model;
    },
    controlPointCount: () => editor.lattice.count,
    controlPoint: (i) => editor.lattice.getPoint(i),
    controlPointToScreen: (i) => {
      const s = editor.picking.screenPoints();
      const r = editor.viewport.canvas.getBoundingClientRect();
      return [r.left + window.scrollX + s[3 * i]!, r.top + window.scrollY + s[3 * i + 1]!];
    },
    selection: () => editor.selection.toArray(),
    // the shape as the next frame draws it: points moved since the last frame (a scrub) go to the deformer first
    deformedPositions: () => {
      if (editor.bound.hasPending) editor.bound.deformPending();
      return Array.from(editor.model?.deformer.deformedPositionsInRoot() ?? []);
    },
    modelReadCheck: () => {
      const m = editor.model;
      if (!m) return { vertices: 0, positions: 0, scene: 0 };
      const positions = m.deformer.deformedPositionsInRoot().length / 3;
      let scene = 0;
      for (const { mesh } of m.sources) scene += mesh.geometry.getAttribute('position')?.count ?? 0;
      return { vertices: m.deformer.vertexCount, positions, scene };
    },
    expectedPositions: () => {
      const out: number[] = [];
      const rest = editor.model?.deformer.restPositionArrays() ?? [];
      for (const arr of rest) {
        for (let i = 0; i < arr.length; i += 3) out.push(...editor.lattice.evaluate([arr[i]!, arr[i + 1]!, arr[i + 2]!]));
      }
      return out;
    },
    latticeJson: () => editor.doc?.lattice ?? '',
    modelInfo: () => ({
      name: editor.model ? editor.model.ref.name : '',
      vertices: editor.model?.deformer.vertexCount ?? 0,
      meshes: editor.model?.deformer.meshCount ?? 0,
    }),
    stats: () => ({ lastUpdateMs: editor.overlays.stats.lastUpdateMs, vertices: editor.model?.deformer.vertexCount ?? 0 }),
    setModel: (name, options) => editor.session.setModel(name, options ?? {}),
    sceneObjects: () => objectProbe(editor),
    latticeStacks: () => stackProbe(editor),
    addObjects: (name, count, detail) => editor.session.objects.add(...Array.from({ length: count }, () => (detail ? { kind: 'builtin' as const, name, detail } : { kind: 'builtin' as const, name }))),
    refitScene: async () => {
      editor.session.objects.clearSelection();
      await editor.structure.refit();
      editor.framing.frame();
    },
    moveControlPoints: (indices, delta) => editor.points.move(indices, delta),
    ui: () => {
      const deformed = editor.model?.deformer.deformedPositionsInRoot() ?? new Float32Array();
      const points = editor.lattice.points;
      let modelMinY = Infinity, latticeMinY = Infinity;
      for (let i = 1; i < deformed.length; i += 3) modelMinY = Math.min(modelMinY, deformed[i]!);
      for (let i = 1; i < points.length; i += 3) latticeMinY = Math.min(latticeMinY, points[i]!);
      const cam = editor.viewport.cameraState();
      const dots = editor.influence.visible ? editor.influence.geometry.getAttribute('position')?.count ?? 0 : 0;
      return {
        boxMode: editor.picking.boxMode, hover: editor.picking.hover, influenceDots: dots,
        undoLabel: editor.docs.history.undoLabel, redoLabel: editor.docs.history.redoLabel,
        gridY: editor.viewport.grid.position.y, modelMinY, latticeMinY,
        camera: { position: cam.position, target: cam.target }, importedModels: editor.importedModels.names,
      };
    },
    worldToScreen: (p) => {
      const r = editor.viewport.canvas.getBoundingClientRect();
      const s = projectPoints(p, editor.viewport.camera, r.width, r.height);
      return [r.left + window.scrollX + s[0]!, r.top + window.scrollY + s[1]!];
    },
    surface: () => {
      const s = editor.surface;
      const pins = s.pins.toArray();
      const pinsDeformed: number[] = [];
      for (let i = 0; i < s.pins.count; i++) pinsDeformed.push(...editor.lattice.evaluate(s.pins.get(i)));
      const d = s.tool.lastDrag;
      const h = s.tool.hover;
      return {
        mode: s.surfaceMode, hoverMarker: s.markers.hoverVisible,
        hover: h ? { rest: [...h.rest], deformed: [...h.deformed] } : null,
        pins, pinsDeformed,
        lastDrag: d ? { rest: [...d.rest], target: [...d.target], solved: [...editor.lattice.evaluate(d.rest)] } : null,
        volume: s.readout.computeNow(),
        statsText: editor.overlays.stats.element.textContent ?? '',
      };
    },
    camera: () => {
      const c = editor.viewport.camera;
      const t = editor.viewport.controls.target;
      const d = c.getWorldDirection(t.clone());
      return { position: c.position.toArray(), target: t.toArray(), direction: d.toArray(), orthographic: editor.viewport.isOrthographic };
    },
    locks: () => editor.transforms.locksText(),
    cursor: () => editor.transforms.cursor.position,
    undoLabel: () => editor.docs.history.undoLabel,
    timeline: {
      keyTimes: () => editor.animation.timeline.animation?.keys.map((k) => k.time) ?? [],
      time: () => editor.animation.timeline.time,
      playing: () => editor.animation.timeline.playing,
      interpolation: () => editor.animation.timeline.animation?.interpolation ?? '',
      latticePoints: () => Array.from(editor.lattice.points),
      poseAt: (t) => (editor.animation.timeline.animation ? Array.from(poseAt(editor.animation.timeline.animation, t).points) : []),
      trackPoint: (t) => {
        const track = editor.animation.strip.element.querySelector('.tl-track')!.getBoundingClientRect();
        return [editor.animation.strip.timeToClientX(t), track.top + track.height / 2];
      },
      onionVisible: () => editor.animation.onionSkin.visibleKeys,
      documentHasAnimation: () => editor.doc?.animation !== undefined,
      gltfInfo: async (bytes) => {
        const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
        const gltf = await new GLTFLoader().parseAsync(new Uint8Array(bytes).buffer, '');
        const morphTargets: number[] = [];
        let targetNames: string[] = [];
        gltf.scene.traverse((o) => {
          const m = o as import('three').Mesh;
          if (!m.isMesh) return;
          morphTargets.push(m.geometry.morphAttributes.position?.length ?? 0);
          if (m.morphTargetDictionary) targetNames = Object.keys(m.morphTargetDictionary);
        });
        return {
          meshes: morphTargets.length, morphTargets, targetNames,
          animations: gltf.animations.map((a) => ({ name: a.name, tracks: a.tracks.length, duration: a.duration })),
        };
      },
    },
    backend: () => editor.backend.name,
    setBackend: (name) => editor.backends.switchTo(name),
    frameTiming: () => ({ ...editor.viewport.timing }),
    gizmoHandles: () => editor.gizmo.handleCount(),
    dragAxes: () => editor.gizmo.dragAxes.axes,
    settle: () => editor.model?.deformer.settle() ?? 0,
    cpuShapeEvaluations: () => editor.model?.deformer.cpuShapeEvaluations ?? 0,
    paint: (options = {}) => {
      const values = options.values ?? true; // the bench reads the timing only (a 1M-vertex copy per move would weigh on it)
      const w = values ? editor.model?.weights : undefined, d = values ? editor.doc?.weights : undefined;
      return {
        mode: editor.paint.paintMode, weights: w ? Array.from(w.values) : null, strength: editor.paint.strength,
        invert: editor.paint.invert, brush: { ...editor.paint.brush }, lastDabMs: editor.paint.lastDabMs, lastStrokeEndMs: editor.paint.lastStrokeEndMs,
        documentWeights: d ? d.chunks.flatMap((c) => Array.from(c)) : null,
      };
    },
    falloffShell: () => {
      const s = editor.helpers.shell;
      const p = s.geometry.getAttribute('position').array as Float32Array;
      const box = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
      for (let i = 0; i < p.length; i++) { box[i % 3] = Math.min(box[i % 3]!, p[i]!); box[3 + (i % 3)] = Math.max(box[3 + (i % 3)]!, p[i]!); }
      return { visible: s.visible, box };
    },
    setPaint: (on, brush) => { if (brush) editor.paint.setBrush(brush); editor.paint.setPaintMode(on); },
  };
}

/** The lattices and, per object, its stack with its rest and deformed positions (root space). */
function stackProbe(editor: Editor): ReturnType<LatticeworkHook['latticeStacks']> {
  const set = editor.bound.lattices;
  const model = editor.model;
  const lattices = set.list().map((l) => ({ id: l.id, name: l.name, json: stringifyLattice(set.latticeOf(l.id)!) }));
  if (!model) return { active: set.activeId, lattices, objects: [] };
  const all = model.deformer.deformedPositionsInRoot();
  let at = 0;
  const objects = model.objects.map((o) => {
    const rest = restPositionsOf(model, [o.id]);
    const deformed = [...all.subarray(at, at + rest.length)];
    at += rest.length;
    return { id: o.id, stack: set.stackOf(o.id), rest: [...rest], deformed };
  });
  return { active: set.activeId, lattices, objects };
}

/** Per object: its outliner row, vertex count and deformed bounds (from the deformer's root-space shape). */
function objectProbe(editor: Editor): ReturnType<LatticeworkHook['sceneObjects']> {
  const model = editor.model;
  if (!model) return [];
  const rows = editor.session.objects.rows();
  const all = model.deformer.deformedPositionsInRoot();
  const counts = model.deformer.restPositionArrays().map((a) => a.length);
  let mesh = 0, at = 0;
  return model.objects.map((o, i) => {
    let n = 0;
    for (let k = 0; k < o.meshCount; k++) n += counts[mesh + k]!;
    mesh += o.meshCount;
    const b = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    for (let j = at; j < at + n; j += 3) {
      for (let c = 0; c < 3; c++) {
        b[c] = Math.min(b[c]!, all[j + c]!);
        b[c + 3] = Math.max(b[c + 3]!, all[j + c]!);
      }
    }
    at += n;
    return { ...rows[i]!, vertices: n / 3, bounds: b };
  });
}
