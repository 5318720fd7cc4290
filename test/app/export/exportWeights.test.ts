// An export of a model with weights deforms by the weights: the paths that evaluate the lattice alone
// (an imported file's own bytes through src/io, the export worker's evaluation) step aside for it.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { fitLattice, stringifyLattice } from '../../../src/core/index.js';
import { exportOffThread } from '../../../src/app/export/exportOffThread.js';
import { exportSceneModel, ownFormatExport } from '../../../src/app/export/exportSceneModel.js';
import { importModel } from '../../../src/app/import/importModel.js';
import { createSceneModel } from '../../../src/app/scene/loadModel.js';
import { moveControlPoints } from '../../../src/app/shared/latticeEdits.js';
import { ModelWeights } from '../../../src/app/weights/modelWeights.js';
import { CpuDeformBackend } from '../../../src/three/DeformBackend.js';
import { installNodeShims } from '../../assets/nodeShims.js';
import { meshWorldPositions } from '../../assets/pointSets.js';

installNodeShims();

describe('export with weights', () => {
  it('an imported OBJ with weight 0 everywhere exports its rest shape, whatever the lattice did', async () => {
    const bytes = readFileSync('test/fixtures/icosphere.obj');
    const ref = { kind: 'file', name: 'icosphere.obj', bytes: bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) } as const;
    const content = await importModel(ref.name, ref.bytes, undefined, { synchronous: true });
    const model = createSceneModel(ref, content, 0, new CpuDeformBackend());
    const lattice = fitLattice(model.deformer.restPositionsInRoot(), { counts: [3, 3, 3] });
    moveControlPoints(lattice, [lattice.index(2, 2, 2)], [0.4, 0.3, 0.2]);
    expect(ownFormatExport(model, 'obj')).toBe(true);
    model.weights = new ModelWeights(new Float32Array(model.deformer.vertexCount)); // all 0
    expect(ownFormatExport(model, 'obj')).toBe(false);
    expect(await exportOffThread(model, stringifyLattice(lattice), 'obj', { runner: () => { throw new Error('no worker wanted'); } })).toBeNull();
    model.deformer.bind(lattice, undefined, model.weights.bindOptions());
    model.deformer.deform(lattice, true);
    const blob = await exportSceneModel(model, stringifyLattice(lattice), 'obj');
    const back = await importModel('out.obj', await blob.arrayBuffer(), undefined, { synchronous: true });
    const rest = model.deformer.restPositionsInRoot();
    const got = meshWorldPositions(back);
    expect(got.length).toBe(rest.length);
    let worst = 0;
    for (let i = 0; i < rest.length; i++) worst = Math.max(worst, Math.abs(got[i]! - rest[i]!));
    expect(worst).toBeLessThan(1e-5);
  });
});
