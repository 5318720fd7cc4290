// node --import tsx benchmark/bake-size.ts [--rings 999] [--segments 999] [--json FILE]
// GLB size of a baked lattice animation (4 keys) on a ~1M-vertex sphere: the lattice over the whole
// model (every vertex moves) and a `keep` lattice over a slab of it (sparse targets pay off), each
// dense, sparse (gltf-transform's sparse accessors) and quantized (gltf-transform's quantize():
// int16 positions and targets, KHR_mesh_quantization). Also the position error of each file
// against the core, as a fraction of the bounding diagonal, and the Khronos validator's error count.
import { Document, Logger, NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { quantize } from '@gltf-transform/functions';
import { writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { addLatticeSkin, bakeMorphAnimation, readGltfPositions } from '../src/io/index.js';
import { coreMeshAt, randomMotion, sampleWeights, skinnedAt, sphereDocument, validateGlb } from '../test/io/morphFixtures.js';

const { values } = parseArgs({ options: { rings: { type: 'string' }, segments: { type: 'string' }, json: { type: 'string' } } });
const rings = Number(values.rings ?? 999), segments = Number(values.segments ?? 999);
const io = new NodeIO().registerExtensions(ALL_EXTENSIONS);

interface Row { case: string; vertices: number; moving: number | null; note: string; bytes: number; mib: number; sparse_accessors: number; error: number; validator_errors: number; bake_ms: number }
const rows: Row[] = [];
const MiB = 1024 * 1024;

function diagonal(p: Float64Array): number {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < p.length; v += 3) for (let c = 0; c < 3; c++) { lo[c] = Math.min(lo[c], p[v + c]); hi[c] = Math.max(hi[c], p[v + c]); }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/** Max |engine − core| over a few times, engine = glTF sampler + targets read back from the file. */
async function playbackError(bytes: Uint8Array, animation: ReturnType<typeof randomMotion>, rest: Float64Array): Promise<number> {
  const doc = await io.readBinary(bytes);
  if (doc.getRoot().listSkins().length > 0) return skinError(doc, animation, rest);
  const node = doc.getRoot().listNodes().find((n) => n.getMesh())!;
  const primitive = node.getMesh()!.listPrimitives()[0];
  const sampler = doc.getRoot().listAnimations()[0].listSamplers()[0];
  const input = sampler.getInput()!.getArray() as Float32Array, output = sampler.getOutput()!.getArray() as Float32Array;
  const position = primitive.getAttribute('POSITION')!;
  const m = node.getWorldMatrix();
  const element: number[] = [0, 0, 0], delta: number[] = [0, 0, 0];
  const last = animation.keys[animation.keys.length - 1].time;
  let worst = 0;
  for (const t of [0.37 * last, 0.71 * last]) {
    const weights = sampleWeights(input, output, sampler.getInterpolation(), t);
    const core = coreMeshAt(animation, rest, t);
    const targets = primitive.listTargets().map((target) => target.getAttribute('POSITION')!);
    for (let v = 0; v < position.getCount(); v++) {
      position.getElement(v, element); // getElement denormalizes quantized values
      const local = [...element];
      targets.forEach((target, i) => { target.getElement(v, delta); for (let c = 0; c < 3; c++) local[c] += weights[i] * delta[c]; });
      for (let r = 0; r < 3; r++) {
        const world = m[r] * local[0] + m[4 + r] * local[1] + m[8 + r] * local[2] + m[12 + r];
        worst = Math.max(worst, Math.abs(world - core[3 * v + r]));
      }
    }
  }
  return worst / diagonal(rest);
}

function skinError(doc: Document, animation: ReturnType<typeof randomMotion>, rest: Float64Array): number {
  const last = animation.keys[animation.keys.length - 1].time;
  let worst = 0;
  for (const t of [0.37 * last, 0.71 * last]) {
    const core = coreMeshAt(animation, rest, t), skinned = skinnedAt(doc, t);
    for (let e = 0; e < core.length; e++) worst = Math.max(worst, Math.abs(skinned[e] - core[e]));
  }
  return worst / diagonal(rest);
}

async function measure(name: string, region: number): Promise<void> {
  const base = sphereDocument(rings, segments);
  const rest = readGltfPositions(base);
  const animation = randomMotion(rest, 4, 'smooth', 5, region);
  const variants: [string, (doc: Document) => Promise<{ sparse: number; moving: number | null; note?: string; ms: number }>][] = [
    ['dense', async (doc) => timed(() => bakeMorphAnimation(doc, animation, { sparseBelow: 0 }))],
    ['sparse', async (doc) => timed(() => bakeMorphAnimation(doc, animation))],
    ['quantized (int16, dense)', async (doc) => {
      // quantize() rewrites the targets densely. Making them sparse again with sparse() gives files
      // the Khronos validator refuses (ACCESSOR_MIN/MAX_MISMATCH on the normalized sparse targets,
      // gltf-transform 4.5.1), so that combination is left out.
      const r = timed(() => bakeMorphAnimation(doc, animation));
      await doc.transform(quantize({ quantizePosition: 16, quantizeNormal: 12 }));
      return r;
    }],
  ];
  variants.push(['lattice skin, 8 joints per vertex (exact only for trilinear)', async (doc) => {
    const start = performance.now();
    const report = addLatticeSkin(doc, animation, { influences: 8 });
    return { sparse: 0, moving: null, note: `${report.truncated} vertices have > 8 weights (truncated)`, ms: performance.now() - start };
  }]);
  for (const [variant, bake] of variants) {
    const doc = variant === 'dense' ? base : sphereDocument(rings, segments);
    doc.setLogger(new Logger(Logger.Verbosity.WARN));
    const { moving, note = '', ms } = await bake(doc);
    const bytes = await io.writeBinary(doc);
    const sparse = sparseAccessorsIn(bytes);
    const error = await playbackError(bytes, animation, rest);
    const issues = await validateGlb(bytes);
    const row = { case: `${name}, ${variant}`, vertices: rest.length / 3, moving, note, bytes: bytes.length, mib: +(bytes.length / MiB).toFixed(1), sparse_accessors: sparse, error: +error.toExponential(2), validator_errors: issues.numErrors, bake_ms: Math.round(ms) };
    rows.push(row);
    console.log(JSON.stringify(row));
  }
}

/** Sparse accessors in the file as written (the GLB's JSON chunk). */
function sparseAccessorsIn(glb: Uint8Array): number {
  const length = new DataView(glb.buffer, glb.byteOffset).getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + length))) as { accessors: { sparse?: unknown }[] };
  return json.accessors.filter((a) => a.sparse).length;
}

function timed(work: () => { sparseAccessors: number; mostMoved: number }): { sparse: number; moving: number; ms: number } {
  const start = performance.now();
  const report = work();
  return { sparse: report.sparseAccessors, moving: report.mostMoved, ms: performance.now() - start };
}

const plain = await io.writeBinary(sphereDocument(rings, segments));
console.log(`rest mesh alone (positions, normals, uint32 indices): ${(plain.length / MiB).toFixed(1)} MiB`);
await measure('lattice over the whole model', 1);
await measure('keep lattice over a 20% slab', 0.2);
console.table(rows);
if (values.json) writeFileSync(values.json, `${JSON.stringify({ rest_bytes: plain.length, rows }, null, 2)}\n`);
