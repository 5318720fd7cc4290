// Counts declared in headers are checked against the bytes present before anything is allocated
// or looped: a tiny file claiming 10^14 records fails at once with a message.
import { describe, expect, it } from 'vitest';
import { checkDeclaredSizes, parseGltfContainer, relativeResourcePath } from '../../src/io/gltfJson.js';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { parsePly } from '../../src/io/ply.js';
import { parseStl } from '../../src/io/stl.js';

const ply = (header: string[], body = ''): Uint8Array => latin1ToBytes(['ply', ...header, 'end_header', ''].join('\n') + body);

describe('PLY header counts', () => {
  it('a 150-byte file declaring 10^14 records of an element with no properties fails at once', () => {
    const bytes = ply(['format binary_little_endian 1.0', 'element junk 100000000000000', 'element vertex 1',
      'property float x', 'property float y', 'property float z'], '\0'.repeat(12));
    expect(bytes.length).toBeLessThan(160);
    expect(() => parsePly(bytes)).toThrow('element junk declares 100000000000000 records but has no properties');
  });

  for (const format of ['ascii', 'binary_little_endian', 'binary_big_endian']) {
    it(`${format}: 2^31 vertices (and 10^14 faces) in a small file are refused before allocating`, () => {
      const vertices = ply([`format ${format} 1.0`, 'element vertex 2147483648', 'property float x', 'property float y', 'property float z'], '0 0 0\n');
      expect(() => parsePly(vertices)).toThrow(/PLY body is too short: element vertex declares 2147483648 records, which need at least \d+ bytes, but the body holds 6/);
      const faces = ply([`format ${format} 1.0`, 'element vertex 1', 'property float x', 'property float y', 'property float z',
        'element face 100000000000000', 'property list uchar int vertex_indices'], '0 0 0 0 0 0 0 0 0 0 0 0 0 0\n');
      expect(() => parsePly(faces)).toThrow(/element face declares 100000000000000 records/);
    });
  }

  it('a count beyond 2^53 is refused as too large', () => {
    expect(() => parsePly(ply(['format ascii 1.0', 'element vertex 99999999999999999999', 'property float x']))).toThrow('count 99999999999999999999 is too large');
  });

  it('an ASCII list that claims more items than the file holds ends with a message, not a loop', () => {
    const bytes = ply(['format ascii 1.0', 'element vertex 1', 'property float x', 'property float y', 'property float z',
      'element face 1', 'property list uchar int vertex_indices'], '0 0 0\n1000000000000 1 2\n');
    expect(() => parsePly(bytes)).toThrow('PLY ends inside element face 1 of 1');
  });

  it('a binary list length beyond the file is refused', () => {
    const head = ply(['format binary_little_endian 1.0', 'element vertex 1', 'property float x', 'property float y', 'property float z',
      'element face 1', 'property list uint int vertex_indices']);
    const body = new Uint8Array(16);
    new DataView(body.buffer).setUint32(12, 0xffffffff, true);
    const bytes = new Uint8Array(head.length + body.length);
    bytes.set(head); bytes.set(body, head.length);
    expect(() => parsePly(bytes)).toThrow(/binary PLY ends inside element face 1 of 1/);
  });
});

describe('STL triangle counts', () => {
  it('a binary STL claiming 2^32-1 triangles in 134 bytes is refused with the counts', () => {
    const bytes = new Uint8Array(134);
    new DataView(bytes.buffer).setUint32(80, 0xffffffff, true);
    expect(() => parseStl(bytes)).toThrow('binary STL says 4294967295 triangles but the file holds 1');
  });
});

function glb(json: unknown, bin?: Uint8Array, jsonLengthOverride?: number): Uint8Array {
  const text = new TextEncoder().encode(JSON.stringify(json).padEnd(Math.ceil(JSON.stringify(json).length / 4) * 4, ' '));
  const binPart = bin ? 8 + bin.length : 0;
  const out = new Uint8Array(12 + 8 + text.length + binPart);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true); view.setUint32(4, 2, true); view.setUint32(8, out.length, true);
  view.setUint32(12, jsonLengthOverride ?? text.length, true); view.setUint32(16, 0x4e4f534a, true);
  out.set(text, 20);
  if (bin) {
    view.setUint32(20 + text.length, bin.length, true); view.setUint32(24 + text.length, 0x004e4942, true);
    out.set(bin, 28 + text.length);
  }
  return out;
}

const accessorJson = (count: number, extra: Record<string, unknown> = {}): Record<string, unknown> => ({
  asset: { version: '2.0' }, buffers: [{ byteLength: 36 }], bufferViews: [{ buffer: 0, byteLength: 36 }],
  accessors: [{ bufferView: 0, componentType: 5126, count, type: 'VEC3' }], ...extra,
});

describe('glTF declared sizes', () => {
  it('GLB chunk lengths beyond the file are refused', () => {
    expect(() => parseGltfContainer(glb({ asset: { version: '2.0' } }, undefined, 1 << 30))).toThrow('the JSON chunk says 1073741824 bytes');
    const withBin = glb({ asset: { version: '2.0' } }, new Uint8Array(8));
    new DataView(withBin.buffer).setUint32(withBin.length - 16, 1 << 30, true);
    expect(() => parseGltfContainer(withBin)).toThrow('the binary chunk says 1073741824 bytes');
  });

  it('accessor counts, bufferViews and buffers must fit the bytes present', () => {
    expect(() => checkDeclaredSizes(accessorJson(3), [36])).not.toThrow();
    expect(() => checkDeclaredSizes(accessorJson(1e12), [36])).toThrow('accessors[0]: 1000000000000 elements need 12000000000000 bytes but bufferView 0 holds 36');
    expect(() => checkDeclaredSizes(accessorJson(3), [20])).toThrow('buffers[0].byteLength is 36 but its data holds 20 bytes');
    expect(() => checkDeclaredSizes({ ...accessorJson(3), bufferViews: [{ buffer: 0, byteOffset: 30, byteLength: 36 }] }, [36])).toThrow('bufferViews[0] (bytes 30..66) does not fit in buffer 0');
    expect(() => checkDeclaredSizes({ ...accessorJson(3), accessors: [{ componentType: 5126, count: 1e12, type: 'VEC3' }] }, [36])).toThrow('with no bufferView');
    expect(() => checkDeclaredSizes({ ...accessorJson(3), accessors: [{ bufferView: 7, componentType: 5126, count: 1, type: 'VEC3' }] }, [36])).toThrow('there is no bufferView 7');
    expect(() => checkDeclaredSizes(accessorJson(3), [-1])).toThrow('bufferViews[0]: buffer 0 has no data');
    expect(() => checkDeclaredSizes({ ...accessorJson(-1) }, [36])).toThrow('accessors[0].count: expected a non-negative integer');
    expect(() => checkDeclaredSizes({
      ...accessorJson(3),
      accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', sparse: { count: 3, indices: { bufferView: 0, componentType: 5125, byteOffset: 30 }, values: { bufferView: 0 } } }],
    }, [36])).toThrow('sparse.indices: 3 entries need 42 bytes');
  });

  it('resource URIs: plain relative paths pass, every escape is refused', () => {
    expect(relativeResourcePath('textures/base%20color.png', 'images[0]')).toBe('textures/base color.png');
    expect(relativeResourcePath('./a/./b.bin', 'buffers[0]')).toBe('a/b.bin');
    for (const uri of ['../a', 'a/../../b', '/abs', 'C:\\x', 'D:/x', '\\\\server\\share', '%2e%2e%2fa', '..%5ca', 'http://x/y', 'a?b', '', '.', 'a%00']) {
      expect(() => relativeResourcePath(uri, 'images[0]'), uri).toThrow(/images\[0\]\.uri/);
    }
  });
});
