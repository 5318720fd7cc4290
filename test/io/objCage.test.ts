import { describe, expect, it } from 'vitest';
import { readObjCage, writeObjCage } from '../../src/io/objCage.js';
import { MeshFormatError } from '../../src/io/formatError.js';
import { icosphere } from '../core/cage/cages.js';

describe('OBJ cages', () => {
  it('reads v and f lines (quads fanned, v/vt/vn corners, negative indices) and writes them back exactly', () => {
    const cage = readObjCage('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3//1 -1\n');
    expect(Array.from(cage.triangles)).toEqual([0, 1, 2, 0, 2, 3]);
    const sphere = icosphere(1);
    const back = readObjCage(writeObjCage(sphere));
    expect(Array.from(back.vertices)).toEqual(Array.from(sphere.vertices));
    expect(Array.from(back.triangles)).toEqual(Array.from(sphere.triangles));
  });

  it('names the line of a face with a missing vertex, and a file with no faces', () => {
    expect(() => readObjCage('v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n')).toThrow(new MeshFormatError('line 4: face refers to vertex "4", which does not exist'));
    expect(() => readObjCage('v 0 0 0\n')).toThrow(/no faces/);
  });
});
