import { describe, expect, it } from 'vitest';
import { createAnimation, fitLattice, stringifyAnimation } from '../../../src/core/index.js';
import { DEFAULT_FIT, type EditorDocument, type FitSettings } from '../../../src/app/document/document.js';
import { ImportedModels } from '../../../src/app/document/importedModels.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import type { SceneModel } from '../../../src/app/model/sceneModel.js';
import { Session, type SessionHost } from '../../../src/app/session/session.js';
import { DEFAULT_VIEW, type ViewSettings } from '../../../src/app/viewStyle/viewSettings.js';

/** A host whose loader fails for the restored model and loads the default; records what the rooms were given. */
function failingRestoreHost(load: () => Promise<never> = () => Promise.reject(new Error('lattice: not JSON'))) {
  const seen = { animation: 'unset' as string | undefined, defaultLoaded: false, loads: 0 };
  const view: ViewSettings = { ...DEFAULT_VIEW };
  let fit: FitSettings = { ...DEFAULT_FIT };
  let model: SceneModel | null = null;
  const importedModels = new ImportedModels();
  const host: SessionHost = {
    run: (job) => Promise.resolve(job()),
    loader: {
      load: () => { seen.loads++; return load(); },
      loadScene: () => { seen.loads++; return load(); },
      changeObjects: () => Promise.resolve(false),
      loadDefault: () => { seen.defaultLoaded = true; model = {} as SceneModel; return Promise.resolve(); },
      switchModel: () => Promise.resolve(),
      setSubdivision: () => Promise.resolve(),
    },
    docs: { adopt: () => undefined, restorePersisted: () => undefined, persisted: () => undefined, history: {} as never, doc: null, commit: () => undefined },
    importedModels,
    viewport: { setCameraState: () => undefined, cameraState: () => ({}) as never },
    model: () => model,
    view: () => view,
    setFit: (f) => { fit = f; },
    adoptAnimation: (text) => { seen.animation = text; },
    adoptExtras: () => undefined,
    resetForNew: () => undefined,
    started: () => undefined,
  };
  return { host, seen, view, fit: () => fit, importedModels };
}

function validAnimation(): string {
  const lattice = fitLattice(new Float32Array([0, 0, 0, 1, 1, 1]), { counts: [2, 2, 2] });
  return stringifyAnimation(createAnimation({ lattice, keys: [{ time: 0, points: lattice.points }] }));
}

describe('Session.init with a saved session that fails to load', () => {
  it('says why and starts the default scene with nothing of the failed record (no imports, animation, view or fit)', async () => {
    const { host, seen, view, fit, importedModels } = failingRestoreHost();
    const doc: EditorDocument = {
      model: { kind: 'file', name: 'scan.ply', bytes: new ArrayBuffer(8) }, lattice: '{', subdivision: 0,
      fit: { oriented: true, padding: 0.3 }, animation: validAnimation(),
    };
    const failure = await new Session(host, createEditorEvents()).init({
      doc, view: { wireframe: !DEFAULT_VIEW.wireframe, opacity: 0.4 }, imported: [{ name: 'scan.ply', bytes: new ArrayBuffer(8) }],
    });
    expect(failure).toBe('lattice: not JSON');
    expect(seen.defaultLoaded).toBe(true);
    expect(importedModels.all).toEqual([]);
    expect(seen.animation).toBeUndefined();
    expect(view).toEqual(DEFAULT_VIEW);
    expect(fit()).toEqual(DEFAULT_FIT);
  });

  it('fails the restore on a saved animation that does not read, before loading anything (the record is kept aside whole)', async () => {
    const { host, seen, importedModels } = failingRestoreHost(() => Promise.reject(new Error('not reached')));
    const doc: EditorDocument = {
      model: { kind: 'builtin', name: 'teapot' }, lattice: '{}', subdivision: 0, fit: { ...DEFAULT_FIT }, animation: '{"format": 1',
    };
    const failure = await new Session(host, createEditorEvents()).init({ doc, imported: [{ name: 'a.obj', bytes: new ArrayBuffer(4) }] });
    expect(failure).toMatch(/^the saved animation/);
    expect(seen.loads).toBe(0);
    expect(seen.defaultLoaded).toBe(true);
    expect(seen.animation).toBeUndefined();
    expect(importedModels.all).toEqual([]);
  });
});
