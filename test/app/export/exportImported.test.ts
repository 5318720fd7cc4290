// The editor's export of an imported file is `ffd deform` with the editor's saved lattice, byte for byte.
import 'fake-indexeddb/auto';
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice, stringifyLattice } from '../../../src/core/index.js';
import { exportSceneModel, EXPORT_FORMATS, type ExportFormat } from '../../../src/app/export/exportSceneModel.js';
import { IMPORT_EXTENSIONS, importModel } from '../../../src/app/import/importModel.js';
import { clearState, loadState, saveState } from '../../../src/app/autosave/persistence.js';
import { disposeSceneModel } from '../../../src/app/model/sceneModel.js';
import { createSceneModel } from '../../../src/app/scene/loadModel.js';
import { createBuiltinModel } from '../../../src/app/assets/builtinModels.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { MESH_EXTENSIONS } from '../../../src/io/meshFormat.js';
import { runCli, withTempDir } from '../../cli/cliHarness.js';
import { realFiles, type RealFile } from '../../io/realFiles.js';

const files = (await realFiles()).filter((f) => f.format !== 'xyz');
const extensionOf = (f: RealFile): string => (f.format === 'gltf' ? 'gltf' : f.format);
const exportFormatOf = (f: RealFile): ExportFormat => (f.format === 'gltf' ? 'glb' : f.format as ExportFormat);

afterEach(() => clearState());

/**
 * The editor's way: import the file, fit and bend a lattice around what it shows, autosave (the
 * file's bytes and the lattice text go to IndexedDB), reload, export.
 */
async function editorExport(file: RealFile): Promise<{ bytes: Uint8Array; lattice: string }> {
  const name = `model.${extensionOf(file)}`;
  const bytes = file.bytes.slice().buffer as ArrayBuffer;
  const content = await importModel(name, bytes);
  const model = createSceneModel({ kind: 'file', name, bytes }, content, 0, new CpuDeformBackend());
  const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4], padding: 0.05 });
  const q = lattice.index(1, 2, 2), [x, y, z] = lattice.getPoint(q);
  lattice.setPoint(q, [x + 0.3, y - 0.2, z + 0.25]);
  model.deformer.bind(lattice);
  model.deformer.deform(lattice, true);
  await saveState({ version: 1, model: { kind: 'file', name, bytes }, lattice: stringifyLattice(lattice), settings: {}, subdivision: 0 });
  disposeSceneModel(model);

  const saved = (await loadState())!;
  expect(saved.model.kind).toBe('file');
  const ref = saved.model as { kind: 'file'; name: string; bytes: ArrayBuffer };
  expect(new Uint8Array(ref.bytes)).toEqual(file.bytes); // the original bytes are kept with the model
  const reloaded = createSceneModel(ref, await importModel(ref.name, ref.bytes), 0, new CpuDeformBackend());
  const blob = await exportSceneModel(reloaded, saved.lattice, exportFormatOf(file));
  disposeSceneModel(reloaded);
  return { bytes: new Uint8Array(await blob.arrayBuffer()), lattice: saved.lattice };
}

describe('exporting an imported file', () => {
  it.each(files.map((f) => [f.name, f]))('%s: the editor writes what ffd deform writes with its saved lattice', async (_, f) => {
    const file = f as RealFile;
    const editor = await editorExport(file);
    await withTempDir(async (dir) => {
      const input = join(dir, `in.${extensionOf(file)}`), out = join(dir, `out.${exportFormatOf(file)}`);
      await writeFile(input, file.bytes);
      await writeFile(join(dir, 'saved.json'), editor.lattice);
      const run = await runCli(['deform', '--lattice', join(dir, 'saved.json'), input, '--out', out]);
      expect(run.code, run.stderr).toBe(0);
      const cli = new Uint8Array(await readFile(out));
      expect(editor.bytes.length).toBe(cli.length);
      expect(Buffer.compare(Buffer.from(editor.bytes), Buffer.from(cli))).toBe(0);
    });
    // it really moved, and text files kept every line that is not a coordinate
    expect(Buffer.compare(Buffer.from(editor.bytes), Buffer.from(file.bytes))).not.toBe(0);
    if (file.format === 'obj') {
      const before = new TextDecoder('latin1').decode(file.bytes).split('\n');
      const after = new TextDecoder('latin1').decode(editor.bytes).split('\n');
      expect(after.length).toBe(before.length);
      expect(after.filter((line, i) => line !== before[i] && !/^vn? /.test(line))).toEqual([]);
    }
  });

  it('a built-in model (or another format) goes through the three.js exporters, indexed with shared vertices', async () => {
    const content = createBuiltinModel('bunny');
    const model = createSceneModel({ kind: 'builtin', name: 'bunny' }, content, 0, new CpuDeformBackend());
    const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [4, 4, 4] });
    model.deformer.bind(lattice);
    model.deformer.deform(lattice, true);
    const obj = await (await exportSceneModel(model, stringifyLattice(lattice), 'obj')).text();
    const v = obj.split('\n').filter((l) => l.startsWith('v ')).length;
    const faces = obj.split('\n').filter((l) => l.startsWith('f ')).length;
    expect(v).toBeLessThan(faces); // a closed triangle mesh has about half as many vertices as faces; soup has 3×
    const ply = new TextDecoder().decode((await (await exportSceneModel(model, stringifyLattice(lattice), 'ply')).arrayBuffer()).slice(0, 400));
    const plyVertices = Number(/element vertex (\d+)/.exec(ply)![1]), plyFaces = Number(/element face (\d+)/.exec(ply)![1]);
    expect(plyVertices).toBe(v);
    expect(plyVertices).toBeLessThan(plyFaces);
    const glb = new Uint8Array(await (await exportSceneModel(model, stringifyLattice(lattice), 'glb')).arrayBuffer());
    const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + new DataView(glb.buffer).getUint32(12, true))));
    expect(json.meshes[0].primitives[0].indices).toBeDefined();
    disposeSceneModel(model);

    // an imported OBJ exported as STL: converted by three.js (the io path keeps formats)
    const blender = files.find((f) => f.name === 'Blender-style OBJ')!;
    const bytes = blender.bytes.slice().buffer as ArrayBuffer;
    const imported = createSceneModel({ kind: 'file', name: 'b.obj', bytes }, await importModel('b.obj', bytes), 0, new CpuDeformBackend());
    imported.deformer.bind(lattice);
    const stl = new Uint8Array(await (await exportSceneModel(imported, stringifyLattice(lattice), 'stl')).arrayBuffer());
    expect(stl.length).toBe(84 + 50 * new DataView(stl.buffer).getUint32(80, true));
    disposeSceneModel(imported);
  });

  it('the editor imports the surface formats of the one list ffd reads', () => {
    expect(IMPORT_EXTENSIONS.map((e) => `.${e}`)).toEqual(MESH_EXTENSIONS.filter((e) => e !== '.xyz'));
    expect(EXPORT_FORMATS.every((f) => MESH_EXTENSIONS.includes(`.${f}`))).toBe(true);
    void THREE;
  });
});
