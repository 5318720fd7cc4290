// ffd deform --lattice L.json IN --out OUT
import { meshFormatFamily } from '../io/meshFormat.js';
import { UsageError } from './cliErrors.js';
import type { CliOutput } from './cliOutput.js';
import { blamingFile } from './cliFiles.js';
import { formatOfArgument, readLattice } from './commandInputs.js';
import { deformMesh } from '../io/deformMesh.js';
import { loadMesh } from './meshFiles.js';

export interface DeformOptions {
  lattice: string;
  out: string;
}

export async function runDeform(input: string, options: DeformOptions, output: CliOutput): Promise<void> {
  const inFormat = formatOfArgument(input);
  const outFormat = formatOfArgument(options.out);
  // Keeping everything but the coordinates only makes sense within a format (.gltf <-> .glb is
  // the same data, so that conversion is allowed).
  if (meshFormatFamily(inFormat) !== meshFormatFamily(outFormat)) {
    throw new UsageError(`--out ${options.out}: cannot write a .${inFormat} input as .${outFormat}; use the input's format`);
  }
  const lattice = await readLattice(options.lattice);
  const mesh = await loadMesh(input, inFormat);
  for (const warning of mesh.warnings) output.stderr(`ffd: warning: ${input}: ${warning}\n`);
  // read -> deform -> write; a deformation that would overflow float64 names the input's vertex
  await blamingFile(input, () => deformMesh(lattice, mesh.document));
  await mesh.write(options.out, outFormat);
}
