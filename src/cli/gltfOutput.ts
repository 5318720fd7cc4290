// Writes a .gltf and its .bin/images as one set that lands whole (see outputSet.ts):
//
// 1. Names. Every resource gets a name that does not exist in the output folder yet — a buffer
//    `<out>.bin` (`<out>_2.bin`... for more), else `<out>.1.bin`, `<out>.2.bin`...; an image keeps
//    its input URI (subfolders such as `textures/` are created) unless a different file has that
//    name, then `base.1.png`... An existing file with the image's exact bytes is reused as is.
//    So nothing is ever replaced but the .gltf itself: not the input's .bin, not another image,
//    not a file another model uses. Names never collide with each other (case-insensitively).
// 2. Everything is written to temporaries, the resources renamed to their (new) names, the .gltf
//    renamed last. Until that last rename the old .gltf and its old files are untouched; on a
//    failure or signal the new names are removed again.
// 3. After the .gltf is in place, the old .gltf's own buffers (named after the output, `<out>.bin`,
//    `<out>.N.bin`..., referenced by the old .gltf, not by the new one and not by the input) are
//    removed, so writing the same output again alternates between `<out>.bin` and `<out>.1.bin`.
import type { Document, NodeIO } from '@gltf-transform/core';
import { lstat, mkdir, readFile, realpath, rm, rmdir } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import { externalResources, parseGltfContainer, relativeResourcePath, resourceUri } from '../io/gltfJson.js';
import { outputTarget } from './atomicWrite.js';
import { InputError } from './cliErrors.js';
import { isInside } from './gltfFiles.js';
import { OutputBatch } from './outputBatch.js';
import { NODE_WRITE_FS, type WriteFs } from './outputSet.js';

/** Longest file name (bytes) on the file systems we target (NAME_MAX). */
const NAME_MAX = 255;

const EXTENSION_OF_MIME: Readonly<Record<string, string>> = {
  'image/png': 'png', 'image/jpeg': 'jpg', 'image/webp': 'webp', 'image/ktx2': 'ktx2', 'image/avif': 'avif', 'image/gif': 'gif',
};

export interface GltfSetSource {
  /** Real path of the input .gltf/.glb. */
  readonly inputFile: string;
  /** Real paths of the files the input references: never replaced, never removed. */
  readonly inputResources: ReadonlySet<string>;
  /** The input's image URIs naming files (others, e.g. data: URIs read into memory, get new names). */
  readonly imageUris: ReadonlySet<string>;
}

export async function writeGltfSet(
  io: NodeIO, document: Document, out: string, source: GltfSetSource, fs: WriteFs = NODE_WRITE_FS,
): Promise<void> {
  // one output: only its last rename (the .gltf) replaces anything, so nothing needs keeping
  const batch = new OutputBatch(fs, { restoreReplaced: false });
  try {
    await stageGltfSet(io, document, out, source, batch);
    await batch.commit();
  } catch (error) {
    await batch.abort();
    throw error;
  }
}

/**
 * writeGltfSet's files staged into `batch` (committed by the caller with the rest of it): the .gltf
 * last; after the commit the old set's own buffers go, after an abort the folders made for images.
 */
export async function stageGltfSet(io: NodeIO, document: Document, out: string, source: GltfSetSource, batch: OutputBatch): Promise<void> {
  const target = await outputTarget(out);
  const folder = await realpath(dirname(target.path));
  const outPath = join(folder, basename(target.path));
  if (source.inputResources.has(outPath)) throw new InputError(out, 'is a file the input references; choose another output name');
  // Writing a model over itself: its old files are the output's own set, not the input's.
  const protectedFiles = outPath === source.inputFile ? new Set<string>() : new Set([source.inputFile, ...source.inputResources]);
  // resource names come from OUT's name, minus what a relative URI may not hold (':' '\\')
  const stem = basename(target.path).replace(/\.gltf$/i, '').replace(/[:\\]/g, '_');
  const claimed = batch.claimedIn(folder);
  claimed.add(basename(target.path).toLowerCase());
  const reused = new Set<string>(); // relative paths of existing identical images: referenced, not written
  const old = await oldSet(outPath, folder);

  const textures = document.getRoot().listTextures();
  for (let t = 0; t < textures.length; t++) {
    const texture = textures[t];
    const image = texture.getImage();
    if (!image) continue;
    const uri = texture.getURI();
    const wanted = uri && source.imageUris.has(uri)
      ? relativeResourcePath(uri, `images[${t}]`)
      : fitName(`${stem}_image${t + 1}`, `.${EXTENSION_OF_MIME[texture.getMimeType()] ?? 'bin'}`);
    const chosen = await freeName(folder, wanted, claimed, image);
    // an unchanged name keeps its original spelling (percent-encoding included)
    texture.setURI(chosen.path === wanted && uri && source.imageUris.has(uri) ? uri : resourceUri(chosen.path));
    if (chosen.reused) reused.add(chosen.path);
  }
  const buffers = document.getRoot().listBuffers();
  for (let b = 0; b < buffers.length; b++) {
    const wanted = fitName(buffers.length === 1 || b === 0 ? stem : `${stem}_${b + 1}`, '.bin');
    const chosen = await freeName(folder, wanted, claimed, null);
    buffers[b].setURI(resourceUri(chosen.path));
  }

  const { json, resources } = await io.writeJSON(document);
  const writes = new Map<string, Uint8Array>(); // relative path -> bytes
  for (const [uri, data] of Object.entries(resources)) {
    const path = relativeResourcePath(uri, 'output resource');
    if (!reused.has(path)) writes.set(path, data);
  }

  const madeFolders: string[] = [];
  batch.afterAbort(async () => {
    for (const made of madeFolders.reverse()) await rmdir(made).catch(() => undefined);
  });
  for (const [path, data] of writes) {
    const file = join(folder, ...path.split('/'));
    await makeFolders(folder, path, madeFolders);
    // a subfolder that is a link out of OUT's folder would carry the write outside it
    if (!isInside(folder, await realpath(dirname(file)))) {
      throw new InputError(out, `${path}: its folder is a link to outside the output's folder; ffd writes only inside it`);
    }
    await batch.set.stage(file, data);
    batch.written.add(await realpath(dirname(file)).then((real) => join(real, basename(file))));
  }
  await batch.set.stage(target.path, `${JSON.stringify(json, null, 2)}\n`, target.mode);
  batch.written.add(outPath);
  batch.afterCommit(async () => {
    // every file this batch wrote (other outputs' too) stays
    for (const file of old) {
      if (batch.written.has(file) || protectedFiles.has(file) || !ownBufferName(basename(file), stem)) continue;
      await rm(file, { force: true }).catch(() => undefined);
    }
  });
}

interface Chosen {
  readonly path: string;
  /** An existing file with the same bytes: referenced, not written. */
  readonly reused: boolean;
}

/**
 * `wanted` if it is free (or, with `bytes`, holds exactly those bytes), else `base.1.ext`,
 * `base.2.ext`...: never a name already claimed in this run or a different existing file.
 */
async function freeName(folder: string, wanted: string, claimed: Set<string>, bytes: Uint8Array | null): Promise<Chosen> {
  const slash = wanted.lastIndexOf('/');
  const dir = wanted.slice(0, slash + 1), name = wanted.slice(slash + 1);
  const dot = name.lastIndexOf('.');
  const base = dot > 0 ? name.slice(0, dot) : name, ext = dot > 0 ? name.slice(dot) : '';
  for (let k = 0; ; k++) {
    const candidate = k === 0 ? wanted : `${dir}${fitName(`${base}`, `.${k}${ext}`)}`;
    const key = candidate.toLowerCase();
    if (claimed.has(key)) continue;
    const file = join(folder, ...candidate.split('/'));
    const exists = await lstat(file).then(() => true, () => false);
    if (exists && bytes) {
      const same = await readFile(file).then((held) => Buffer.compare(held, bytes) === 0, () => false);
      if (same) { claimed.add(key); return { path: candidate, reused: true }; }
    }
    if (exists) continue;
    claimed.add(key);
    return { path: candidate, reused: false };
  }
}

/** `base + suffix`, with `base` shortened (whole UTF-8 characters) so the name fits NAME_MAX bytes. */
export function fitName(base: string, suffix: string): string {
  const room = NAME_MAX - Buffer.byteLength(suffix);
  let cut = base;
  while (Buffer.byteLength(cut) > room) cut = [...cut].slice(0, -1).join('');
  return cut + suffix;
}

/** Buffers this writer names after the output: `<stem>.bin`, `<stem>_N.bin`, `<stem>.K.bin`, `<stem>_N.K.bin`. */
function ownBufferName(name: string, stem: string): boolean {
  if (!name.toLowerCase().endsWith('.bin')) return false;
  const escaped = stem.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  return new RegExp(`^${escaped}(_\\d+)?(\\.\\d+)?\\.bin$`, 'i').test(name);
}

/** The files (real paths inside `folder`) the existing .gltf at `outPath` references; none if unreadable. */
async function oldSet(outPath: string, folder: string): Promise<string[]> {
  try {
    const { json } = parseGltfContainer(await readFile(outPath));
    const files: string[] = [];
    for (const resource of externalResources(json)) {
      if (!resource.field.startsWith('buffers')) continue;
      const file = await realpath(join(folder, ...resource.path.split('/'))).catch(() => null);
      if (file && isInside(folder, file)) files.push(file);
    }
    return files;
  } catch {
    return [];
  }
}

/** Creates the subfolders of `path` under `folder`, recording the ones it made. */
async function makeFolders(folder: string, path: string, made: string[]): Promise<void> {
  const parts = path.split('/').slice(0, -1);
  let at = folder;
  for (const part of parts) {
    at = join(at, part);
    const created = await mkdir(at).then(() => true, (error: NodeJS.ErrnoException) => {
      if (error.code === 'EEXIST') return false;
      throw error;
    });
    if (created) made.push(at);
  }
}
