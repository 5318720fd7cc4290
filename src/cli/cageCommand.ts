// ffd cage IN --out cage.obj|cage.json [--kind box] [--resolution N] [--offset D]: a starting cage
// that encloses every vertex of the model (a subdivided box).
import { boxCage } from '../core/cage/boxCage.js';
import { stringifyCage } from '../core/cage/cageJson.js';
import { writeObjCage } from '../io/objCage.js';
import { blamingFile, writeOutputFile } from './cliFiles.js';
import type { CliOutput } from './cliOutput.js';
import { formatOfArgument } from './commandInputs.js';
import { UsageError } from './cliErrors.js';
import { loadPositions } from './meshFiles.js';
import { oneLine } from './messageLine.js';
import type { CAGE_KINDS } from './cageOptions.js';

export interface CageCommandOptions {
  out: string;
  kind?: (typeof CAGE_KINDS)[number];
  resolution?: number;
  offset?: number;
}

export async function runCage(input: string, options: CageCommandOptions, output: CliOutput): Promise<void> {
  const out = options.out;
  const json = /\.json$/i.test(out);
  if (!json && !/\.obj$/i.test(out)) throw new UsageError(`--out ${out}: ffd cage writes a cage; the name must end in .obj or .json`);
  const { positions, warnings } = await loadPositions(input, formatOfArgument(input));
  for (const warning of warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  const cage = await blamingFile(input, () => boxCage(positions, { resolution: options.resolution, offset: options.offset }));
  const data = json
    ? stringifyCage({ cage, posed: cage.vertices, coordinates: 'mvc' })
    : writeObjCage(cage, cage.vertices, `ffd cage: box around ${input}, ${cage.triangles.length / 3} triangles`);
  await writeOutputFile(out, data);
}
