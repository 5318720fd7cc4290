// ffd deform's cage options: --cage C.json (latticework/cage: rest and posed), or --cage REST.obj
// --cage-deformed POSED.obj (same topology), with --coordinates mvc|green.
import { cageFromPair, parseCage, type CageDocument } from '../core/cage/cageJson.js';
import { validateCage } from '../core/cage/cage.js';
import { type CageCoordinates } from '../core/cage/cageBinding.js';
import { readObjCage } from '../io/objCage.js';
import { blamingFile, readInputFile } from './cliFiles.js';
import { UsageError } from './cliErrors.js';

export interface CageOptions {
  cage?: string;
  cageDeformed?: string;
  coordinates?: CageCoordinates;
}

/** Reads and validates the cage the options name; problems name the file. */
export async function readCageOptions(options: CageOptions): Promise<CageDocument> {
  const path = options.cage!;
  if (/\.json$/i.test(path)) {
    if (options.cageDeformed !== undefined) throw new UsageError(`--cage-deformed: a .json cage (${path}) holds its posed vertices; give --cage-deformed only with an .obj rest cage`);
    const bytes = await readInputFile(path);
    const document = await blamingFile(path, () => parseCage(new TextDecoder().decode(bytes)));
    return options.coordinates ? { ...document, coordinates: options.coordinates } : document;
  }
  if (!/\.obj$/i.test(path)) throw new UsageError(`--cage ${path}: expected a .json cage file or an .obj rest cage`);
  const posedPath = options.cageDeformed;
  if (posedPath === undefined) throw new UsageError(`--cage ${path}: an .obj rest cage needs --cage-deformed POSED.obj (the same cage, moved)`);
  if (!/\.obj$/i.test(posedPath)) throw new UsageError(`--cage-deformed ${posedPath}: expected an .obj file`);
  const rest = await readObjFile(path);
  await blamingFile(path, () => validateCage(rest));
  const posed = await readObjFile(posedPath);
  return blamingFile(posedPath, () => cageFromPair(rest, posed, options.coordinates ?? 'mvc', { rest: path, posed: posedPath }));
}

async function readObjFile(path: string) {
  const bytes = await readInputFile(path);
  return blamingFile(path, () => readObjCage(bytes));
}
