// ffd deform's weight options: --weights NAME (a glTF attribute / PLY property), --weights-file F
// (a sidecar, one number per vertex), --strength S, --invert-weights; and --falloff D.
import { FfdError } from '../core/errors.js';
import { type BindWeights } from '../core/evaluate/pointScale.js';
import type { MeshDocument } from '../io/meshDocument.js';
import { parseWeightsText } from '../io/weightsText.js';
import { blamingFile, readInputFile } from './cliFiles.js';
import { UsageError } from './cliErrors.js';

export interface WeightOptions {
  weights?: string;
  weightsFile?: string;
  strength?: number;
  invertWeights?: boolean;
}

/** --strength: a finite number (Blender's modifier strength; 0 leaves every vertex alone). */
export function parseStrength(text: string): number {
  const s = /^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$/.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(s)) throw new UsageError(`--strength must be a number, got "${text}"`);
  return s;
}

/** --falloff: a positive distance in world units. */
export function parseFalloffDistance(text: string): number {
  const d = /^\s*(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*$/.test(text) ? Number(text) : NaN;
  if (!(d > 0) || !Number.isFinite(d)) throw new UsageError(`--falloff must be a positive distance (world units), got "${text}"`);
  return d;
}

/**
 * The weights the options ask for, read and checked (the error names the file and what is wrong),
 * or undefined for none. `named` reads attribute/property NAME from the input document.
 */
export async function weightsOf(options: WeightOptions, input: string, document: MeshDocument,
  named: (name: string) => Float64Array): Promise<BindWeights | undefined> {
  if (options.weights !== undefined && options.weightsFile !== undefined) throw new UsageError('--weights and --weights-file: give one of them');
  if (options.invertWeights && options.weights === undefined && options.weightsFile === undefined) {
    throw new UsageError('--invert-weights needs --weights NAME or --weights-file F');
  }
  const count = document.positions.length / 3;
  let weights: Float64Array | undefined;
  if (options.weightsFile !== undefined) {
    const file = options.weightsFile;
    const bytes = await readInputFile(file);
    weights = await blamingFile(file, () => parseWeightsText(new TextDecoder().decode(bytes), count));
  } else if (options.weights !== undefined) {
    const name = options.weights;
    weights = await blamingFile(input, () => {
      const values = named(name);
      for (let v = 0; v < values.length; v++) {
        if (!(values[v] >= 0 && values[v] <= 1)) throw new FfdError(`--weights ${name}: vertex ${v + 1} has weight ${values[v]}, expected a number in [0, 1]`);
      }
      return values;
    });
  }
  if (weights === undefined && options.strength === undefined) return undefined;
  return { weights, strength: options.strength, invertWeights: options.invertWeights ?? false };
}
