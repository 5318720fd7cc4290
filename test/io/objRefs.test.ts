// OBJ (normal, vertex) pairs are deduplicated without a hash set (which caps at 2^24 entries):
// checked against a plain Set-based reference, and OBJ parsing from bytes equals parsing from text.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { latin1ToBytes } from '../../src/io/latin1.js';
import { parseObj } from '../../src/io/obj.js';

function referenceRefs(corners: [number, number][]): { normal: number[]; vertex: number[] } {
  const seen = new Set<string>(), normal: number[] = [], vertex: number[] = [];
  for (const [v, n] of corners) {
    const key = `${n}/${v}`;
    if (seen.has(key)) continue;
    seen.add(key);
    normal.push(n);
    vertex.push(v);
  }
  return { normal, vertex };
}

describe('OBJ normal references', () => {
  it('are the distinct (normal, vertex) pairs in order of first use (property, against a Set reference)', () => {
    fc.assert(fc.property(
      fc.integer({ min: 1, max: 6 }), fc.integer({ min: 1, max: 5 }),
      fc.array(fc.tuple(fc.nat(), fc.nat()), { minLength: 3, maxLength: 60 }),
      (vertices, normals, raw) => {
        const corners = raw.map(([v, n]) => [v % vertices, n % normals] as [number, number]);
        const lines = [
          ...Array.from({ length: vertices }, (_, i) => `v ${i} ${i * 2} 0`),
          ...Array.from({ length: normals }, (_, i) => `vn 0 ${i} 1`),
        ];
        for (let c = 0; c + 2 < corners.length; c += 3) {
          lines.push(`f ${corners.slice(c, c + 3).map(([v, n]) => `${v + 1}//${n + 1}`).join(' ')}`);
        }
        const used = corners.slice(0, corners.length - (corners.length % 3));
        const doc = parseObj(`${lines.join('\n')}\n`);
        const expected = referenceRefs(used);
        expect(Array.from(doc.normalRefs!.normal)).toEqual(expected.normal);
        expect(Array.from(doc.normalRefs!.vertex)).toEqual(expected.vertex);
      },
    ));
  });

  it('parsing bytes and text give the same document, and encode() gives the bytes back unchanged', () => {
    const text = '# é\r\nv 1 2 3\r\nv 4.50 5 6 0.5\nvn 0 0 1\nf 1//1 2//1 1//1\n';
    const bytes = latin1ToBytes(text);
    const fromBytes = parseObj(bytes), fromText = parseObj(text);
    expect(fromBytes.positions).toEqual(fromText.positions);
    expect(fromBytes.encode()).toEqual(bytes);
    fromBytes.positions[3] = 7;
    expect(fromBytes.write()).toBe(text.replace('v 4.50 5', 'v 7 5'));
    expect(fromBytes.encode()).toEqual(latin1ToBytes(text.replace('v 4.50 5', 'v 7 5')));
  });
});
