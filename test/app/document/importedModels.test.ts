import { describe, expect, it } from 'vitest';
import { ImportedModels } from '../../../src/app/document/importedModels.js';

describe('ImportedModels', () => {
  it('keeps files in import order, one entry per name, until removed', () => {
    const m = new ImportedModels();
    const a = new ArrayBuffer(1), b = new ArrayBuffer(2), a2 = new ArrayBuffer(3);
    m.add('scene.glb', a);
    m.add('cone.stl', b);
    m.add('scene.glb', a2);
    expect(m.names).toEqual(['scene.glb', 'cone.stl']);
    expect(m.get('scene.glb')?.bytes).toBe(a2);
    expect(m.remove('scene.glb')).toBe(true);
    expect(m.remove('scene.glb')).toBe(false);
    expect(m.names).toEqual(['cone.stl']);
  });

  it('replaceAll skips malformed saved entries', () => {
    const m = new ImportedModels();
    m.replaceAll([{ name: 'ok.obj', bytes: new ArrayBuffer(4) }, { name: '', bytes: new ArrayBuffer(1) }, { name: 'x.obj', bytes: 'nope' }, null]);
    expect(m.names).toEqual(['ok.obj']);
  });
});
