import { describe, expect, it } from 'vitest';
import { MeshFormatError } from '../../src/io/formatError.js';
import { parseObj, readObjPositions } from '../../src/io/obj.js';

const CUBE_CORNER = [
  '# exported by hand \u00e9', // non-ASCII comment survives
  'mtllib cube.mtl',
  'o Corner',
  'v 0.000000 0.000000 0.000000',
  'v 1.000000 0.000000 0.000000 1.0',
  'vn 0 0 1',
  'v  0.0   1.0\t0.0 0.5 0.25 0.125', // odd spacing, w + colour extras
  'vn 0 0 -1',
  'vn 1 0 0',
  'vt 0 0',
  'usemtl red',
  's off',
  'f 1/1/1 2/1/1 3/1/-3',
  'f 3//2 2//2 1//2',
  '',
].join('\r\n');

describe('OBJ', () => {
  it('writes an unchanged document back identically', () => {
    expect(parseObj(CUBE_CORNER).write()).toBe(CUBE_CORNER);
  });

  it('reads positions as float64 in file order, and normals with the vertices that use them', () => {
    const doc = parseObj(CUBE_CORNER);
    expect(Array.from(doc.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(Array.from(doc.normals!)).toEqual([0, 0, 1, 0, 0, -1, 1, 0, 0]);
    const pairs = Array.from(doc.normalRefs!.normal, (n, r) => [n, doc.normalRefs!.vertex[r]]);
    // normal 0 at vertices 0,1,2 (-3 is relative: the first vn); normal 1 at 2,1,0; normal 2 unused.
    expect(pairs.sort()).toEqual([[0, 0], [0, 1], [0, 2], [1, 0], [1, 1], [1, 2]]);
  });

  it('rewrites only v / vn numbers, round-tripping float64 exactly and keeping extra components', () => {
    const doc = parseObj(CUBE_CORNER);
    const moved = [0.1, 1 / 3, -0, 1e-300, 2 ** 53 + 2, -7.25, Math.PI, 1, 0];
    doc.positions.set(moved);
    doc.normals!.set([0.6, 0.8, 0], 0);
    const text = doc.write();
    expect(text).toContain('v 1e-300 9007199254740994 -7.25 1.0\r\n');
    expect(text).toContain('v  3.141592653589793   1.0\t0.0 0.5 0.25 0.125\r\n'); // unchanged numbers keep their spelling
    expect(text).toContain('vn 0.6 0.8 0\r\n');
    expect(text).toContain('vn 0 0 -1\r\nvn 1 0 0\r\n');
    const again = parseObj(text);
    expect(Array.from(again.positions)).toEqual(moved);
    expect(Object.is(again.positions[2], -0)).toBe(true);
    expect(text.split('\r\n').filter((l) => !/^v[n ]/.test(l))).toEqual(CUBE_CORNER.split('\r\n').filter((l) => !/^v[n ]/.test(l)));
  });

  it('names the line and vertex of a bad coordinate', () => {
    expect(() => parseObj('v 1 2 3\nv 1 abc 3\n')).toThrow('line 2: vertex 2 has a non-numeric coordinate "abc"');
    expect(() => parseObj('v 1 2 3\n\nv nan 0 0\n')).toThrow('line 3: vertex 2 has a non-finite coordinate "nan"');
    expect(() => parseObj('v 1e999 0 0\n')).toThrow('line 1: vertex 1 has a non-finite coordinate "1e999"');
    expect(() => parseObj('v 0x10 0 0\n')).toThrow('non-numeric coordinate "0x10"');
    expect(() => parseObj('v 1 2\n')).toThrow('line 1: vertex 1 has 2 coordinates, expected 3');
    expect(() => parseObj('vn 1 2 z\n')).toThrow(MeshFormatError);
  });

  it('rejects an empty mesh and faces that refer past the end', () => {
    expect(() => parseObj('# nothing\no empty\n')).toThrow('no vertices');
    expect(() => parseObj('v 0 0 0\nvn 0 0 1\nf 1//1 2//1 1//2\n')).toThrow('line 3: face refers to vertex 2, but the file defines 1');
    expect(() => parseObj('v 0 0 0\nvn 0 0 1\nf 1//1 1//2 1//1\n')).toThrow('line 3: face refers to normal 2, but the file defines 1');
    expect(() => parseObj('v 0 0 0\nvn 0 0 1\nf 1//x\n')).toThrow('face corner "1//x"');
  });

  it('readObjPositions ignores comments and trailing comments', () => {
    expect(Array.from(readObjPositions('v 1 2 3 # a comment\n#v 9 9 9\nv 4 5 6'))).toEqual([1, 2, 3, 4, 5, 6]);
  });
});
