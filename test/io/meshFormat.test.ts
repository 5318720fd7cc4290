import { describe, expect, it } from 'vitest';
import { FfdError } from '../../src/core/index.js';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { meshFormatFamily, meshFormatOf, parseMeshBytes } from '../../src/io/meshFormat.js';

describe('meshFormatOf', () => {
  it('picks the format by extension, ignoring case and directories', () => {
    expect(meshFormatOf('a/b.c/Bunny.OBJ')).toBe('obj');
    expect(meshFormatOf('scan.xyz')).toBe('xyz');
    expect(meshFormatOf('C:\\m\\part.Stl')).toBe('stl');
    expect(meshFormatOf('x.glb')).toBe('glb');
    expect(meshFormatFamily('glb')).toBe(meshFormatFamily('gltf'));
    expect(meshFormatFamily('obj')).not.toBe(meshFormatFamily('xyz'));
  });

  it('names unsupported extensions', () => {
    expect(() => meshFormatOf('model.fbx')).toThrow('unsupported mesh format ".fbx" (supported: .obj, .stl, .ply, .xyz, .gltf, .glb)');
    expect(() => meshFormatOf('dir.v2/model')).toThrow('no file extension');
    expect(() => meshFormatOf('.obj')).toThrow(FfdError);
  });
});

describe('parseMeshBytes', () => {
  it('round-trips text formats byte for byte, including non-UTF-8 bytes', () => {
    const bytes = new Uint8Array([...latin1ToBytes('# caf'), 0xe9, 0x80, 0xff, ...latin1ToBytes('\nv 1 2 3\n')]);
    const doc = parseMeshBytes('obj', bytes);
    expect(doc.encode()).toEqual(bytes);
    doc.positions[0] = 0.5;
    expect(Array.from(parseMeshBytes('obj', doc.encode()).positions)).toEqual([0.5, 2, 3]);
    expect(doc.encode().subarray(0, 9)).toEqual(bytes.subarray(0, 9));
  });

  it('reports format errors as FfdError', () => {
    expect(() => parseMeshBytes('ply', latin1ToBytes('ply\nformat ascii 1.0\nend_header\n'))).toThrow(FfdError);
    expect(() => parseMeshBytes('xyz', new Uint8Array())).toThrow('no points');
  });
});
