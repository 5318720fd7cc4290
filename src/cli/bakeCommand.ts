// ffd bake --animation A.json IN --out OUT.glb              glTF in → GLB/glTF with morph targets + animation
// ffd bake --animation A.json IN --frames N --out 'f_%04d.obj'  a frame sequence in IN's format
import { statSync, type Stats } from 'node:fs';
import { animationRange, type LatticeAnimation } from '../core/animation/animation.js';
import { parseAnimation } from '../core/animation/animationJson.js';
import { poseAt } from '../core/animation/poseAt.js';
import type { GltfMeshDocument } from '../io/gltf.js';
import { isGltfFormat, meshFormatFamily } from '../io/meshFormat.js';
import { checkMorphAnimation } from '../io/morphAnimation.js';
import { bakeMorphAnimation } from '../io/morphBake.js';
import { deformMesh } from '../io/deformMesh.js';
import { blamingFile, readInputFile } from './cliFiles.js';
import { UsageError } from './cliErrors.js';
import type { CliOutput } from './cliOutput.js';
import type { BakeOptions } from './bakeOptions.js';
import { oneLine } from './messageLine.js';
import { formatOfArgument } from './commandInputs.js';
import { loadMesh } from './meshFiles.js';
import { keepRestPose } from './restPose.js';
import { OutputBatch } from './outputBatch.js';

export async function runBake(input: string, options: BakeOptions, output: CliOutput): Promise<void> {
  const inFormat = formatOfArgument(input);
  if (options.frames !== undefined) return bakeFrames(input, options, options.frames, output);
  const outFormat = formatOfArgument(options.out);
  if (!isGltfFormat(inFormat)) {
    throw new UsageError(`${input}: morph targets need glTF or GLB input; use --frames N for a frame sequence in .${inFormat}`);
  }
  if (!isGltfFormat(outFormat)) throw new UsageError(`--out ${options.out}: morph targets are written as .glb or .gltf`);
  const animation = await readAnimation(options.animation);
  // what the animation file asks of glTF (key count, float32 times) is its fault: said before reading the model
  await blamingFile(options.animation, () => checkMorphAnimation(animation));
  const mesh = await loadMesh(input, inFormat);
  for (const warning of mesh.warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  const document = (mesh.document as GltfMeshDocument).document;
  const report = await blamingFile(input, () => bakeMorphAnimation(document, animation));
  for (const warning of report.warnings) if (!mesh.warnings.includes(warning)) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  await mesh.write(options.out, outFormat);
}

async function bakeFrames(input: string, options: BakeOptions, frames: number, output: CliOutput): Promise<void> {
  const pattern = framePattern(options.out);
  const inFormat = formatOfArgument(input);
  const outFormat = formatOfArgument(pattern.name(0));
  if (meshFormatFamily(inFormat) !== meshFormatFamily(outFormat)) {
    throw new UsageError(`--out ${options.out}: cannot write a .${inFormat} input as .${outFormat}; use the input's format`);
  }
  const animation = await readAnimation(options.animation);
  refuseFramesOverReads(options.out, pattern, frames, [input, options.animation]);
  const [first, last] = animationRange(animation);
  // read once: a frame written over the input could otherwise be read back as the next frame's input
  const mesh = await loadMesh(input, inFormat);
  for (const warning of mesh.warnings) output.stderr(`${oneLine(`ffd: warning: ${input}: ${warning}`)}\n`);
  const restore = keepRestPose(mesh.document);
  // the whole sequence or nothing: every frame is staged, then all are renamed into place (outputBatch.ts)
  const batch = new OutputBatch();
  try {
    for (let f = 0; f < frames; f++) {
      const t = frames === 1 ? first : first + (f / (frames - 1)) * (last - first);
      // each frame is `ffd deform` of the input as read with the pose at t
      restore();
      await blamingFile(input, () => deformMesh(poseAt(animation, t), mesh.document));
      await mesh.stage(pattern.name(f), outFormat, batch);
    }
    await batch.commit();
  } catch (error) {
    await batch.abort();
    throw error;
  }
}

/**
 * No frame may replace a file this command reads (the input, the animation): the same file by
 * device and inode, so a link or another spelling of the path is caught too. A name that does not
 * exist yet cannot be one of them. Checked for every frame before anything is read or written.
 */
function refuseFramesOverReads(out: string, pattern: { name(frame: number): string }, frames: number, reads: string[]): void {
  const identities = reads.map((path) => ({ path, stat: identity(path) }));
  for (let f = 0; f < frames; f++) {
    const name = pattern.name(f);
    const stat = identity(name);
    if (!stat) continue;
    const read = identities.find((r) => r.stat && r.stat.dev === stat.dev && r.stat.ino === stat.ino);
    if (read) throw new UsageError(`--out ${out}: frame ${f} (${name}) is ${read.path}, which this command reads; write the frames elsewhere`);
  }
}

/** The file a name leads to (links followed), or undefined where there is none to reach (the write then says why). */
function identity(path: string): Stats | undefined {
  try {
    return statSync(path);
  } catch {
    return undefined;
  }
}

/** printf-style fields: `%%` is a percent sign, `%d` / `%4d` / `%04d` the frame number, any other `%` is an error. */
const FIELDS = /%%|%(\d*)d|%/g;

/** The widest frame-number field (frame numbers have at most 5 digits; wider is only padding). */
export const MAX_FIELD_WIDTH = 16;

/** `frame_%04d.obj` → frame f as `frame_0007.obj`; the pattern needs exactly one frame-number field. */
export function framePattern(out: string): { name(frame: number): string } {
  let numbers = 0, stray = false, width = 0;
  for (const [field, digits] of out.matchAll(FIELDS)) {
    if (field === '%') stray = true;
    else if (field !== '%%') { numbers++; width = Math.max(width, digits ? Number(digits) : 0); }
  }
  if (numbers !== 1 || stray) {
    throw new UsageError(`--out ${out}: with --frames, --out needs exactly one frame-number field such as %04d (e.g. frame_%04d.obj)`);
  }
  // bounded before anything runs: a %99999d would otherwise fail only at the first write, naming a 100,000-character file
  if (width > MAX_FIELD_WIDTH) throw new UsageError(`--out ${out}: the frame-number field's width is ${width}; at most ${MAX_FIELD_WIDTH}`);
  return {
    name: (frame) => out.replace(FIELDS, (field, width?: string) => {
      if (field === '%%') return '%';
      return width ? String(frame).padStart(Number(width), width.startsWith('0') ? '0' : ' ') : String(frame);
    }),
  };
}

async function readAnimation(path: string): Promise<LatticeAnimation> {
  const bytes = await readInputFile(path);
  return blamingFile(path, () => parseAnimation(new TextDecoder().decode(bytes), path));
}
