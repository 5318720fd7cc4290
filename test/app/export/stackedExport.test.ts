// A scene with a lattice stack exports what it shows: the page's bindings (which compose the stack) write
// the evaluated geometry; the file's own-bytes path and the worker, which deform by one lattice, decline.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { fitLattice, stringifyLattice, type Vec3 } from '../../../src/core/index.js';
import { exportSceneModel, ownFormatExport } from '../../../src/app/export/exportSceneModel.js';
import { exportOffThread, type ExportRunner } from '../../../src/app/export/exportOffThread.js';
import { importModel } from '../../../src/app/import/importModel.js';
import { createSceneModel } from '../../../src/app/scene/loadModel.js';
import { BoundModel } from '../../../src/app/scene/boundModel.js';
import { StackBackend } from '../../../src/app/scene/latticeStack.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import { collectMeshes } from '../../../src/three/boundMesh.js';
import { installNodeShims } from '../../assets/nodeShims.js';

installNodeShims();

describe('exporting a scene with a lattice stack', () => {
  it('writes the composed stack (the file\'s own path and the worker decline)', async () => {
    const name = 'cylinder.ply';
    const bytes = (await readFile(join('test/fixtures', name))).buffer.slice(0) as ArrayBuffer;
    const model = createSceneModel({ kind: 'file', name, bytes }, await importModel(name, bytes), 0, new StackBackend(new CpuDeformBackend()));
    const rest = model.deformer.restPositionsInRoot();
    const l1 = fitLattice(rest, { counts: [3, 3, 3] });
    l1.setPoint(13, l1.getPoint(13).map((v, c) => v + [0.2, 0.1, 0][c]!) as Vec3);
    model.deformer.bind(l1);
    const bound = new BoundModel(new THREE.Scene(), createEditorEvents());
    bound.install(model, l1);
    expect(ownFormatExport(model, 'ply')).toBe(true); // one lattice: the file's own bytes, as before
    const l2 = fitLattice(rest, { counts: [3, 3, 3], padding: 0.3 });
    l2.setPoint(4, l2.getPoint(4).map((v, c) => v + [0, 0.3, 0.2][c]!) as Vec3);
    bound.lattices.add(l2, undefined, ['o1'], ['o1']);
    bound.rebind(l2);
    expect(model.stacked).toBe(true);
    expect(ownFormatExport(model, 'ply')).toBe(false);
    const requests: string[] = [];
    const runner = { evaluate: async () => { requests.push('evaluate'); return []; }, write: async () => { requests.push('write'); return new Blob(); }, close() {} } as unknown as ExportRunner;
    expect(await exportOffThread(model, stringifyLattice(l2), 'ply', { runner: () => runner })).toBeNull();
    expect(requests).toEqual([]);

    const blob = await exportSceneModel(model, stringifyLattice(l2), 'ply');
    const written = collectMeshes(await importModel('out.ply', await blob.arrayBuffer()));
    const got = written.flatMap((m) => [...(m.geometry.getAttribute('position').array as Float32Array)]);
    const shown = model.deformer.deformedPositionsInRoot();
    expect(got.length).toBe(shown.length);
    let worst = 0;
    for (let i = 0; i < rest.length; i += 3) {
      // the stack by hand: l1, then l2 on its output
      let p: Vec3 = [rest[i]!, rest[i + 1]!, rest[i + 2]!];
      for (const l of [l1, l2]) p = l.evaluate(p).map(Math.fround) as Vec3;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[i + c]! - p[c]!));
    }
    expect(worst).toBeLessThan(1e-5);
  });
});
