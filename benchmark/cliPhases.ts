// node --import tsx benchmark/cliPhases.ts LATTICE IN OUT: what one `ffd deform --threads 1` spends
// in each phase, in a fresh process (as cold as the CLI): prints one JSON line of ms per phase.
// bind and evaluate are timed on their own first (FfdBinding, as deformMesh does), then deformMesh
// itself does the real change ("deform": bind + evaluate + the range checks and copy back).
import { performance } from 'node:perf_hooks';
const t0 = performance.now();
const { FfdBinding } = await import('../src/core/index.js');
const { readInputFile, writeOutputFile } = await import('../src/cli/cliFiles.js');
const { readLattice, formatOfArgument } = await import('../src/cli/commandInputs.js');
const { parseMeshBytes, isGltfFormat } = await import('../src/io/meshFormat.js');
const { loadMesh } = await import('../src/cli/meshFiles.js');
const { deformMesh } = await import('../src/io/deformMesh.js');

const [latticePath, input, out] = process.argv.slice(2);
const ms: Record<string, number> = { import: performance.now() - t0 };
let at = performance.now();
const lap = (name: string): void => { const now = performance.now(); ms[name] = now - at; at = now; };

const lattice = await readLattice(latticePath);
lap('lattice');
const format = formatOfArgument(input);
let encode: () => Promise<void>;
let document;
if (isGltfFormat(format)) {
  const mesh = await loadMesh(input, format);
  lap('read+parse');
  document = mesh.document;
  encode = () => mesh.write(out, format);
} else {
  const bytes = await readInputFile(input);
  lap('read');
  const doc = parseMeshBytes(format, bytes);
  lap('parse');
  document = doc;
  encode = async () => {
    const encoded = doc.encode();
    lap('format');
    await writeOutputFile(out, encoded);
  };
}
const binding = FfdBinding.bind(lattice, document.positions, document.normals ?? undefined);
lap('bind');
binding.evaluate(lattice, { positions: new Float64Array(document.positions.length) });
lap('evaluate');
deformMesh(lattice, document);
lap('deform');
await encode();
lap(isGltfFormat(format) ? 'format+write' : 'write');
ms.total = performance.now() - t0;
console.log(JSON.stringify(ms));
