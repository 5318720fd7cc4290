#!/usr/bin/env node
// Compiles the hand-written .wat modules with the `wabt` npm package (a devDependency) and writes
// a generated .ts per module (base64 of the wasm), which is committed: nothing needs wabt at run
// time. A .wat's `;; @template` blocks are expanded first (`expandTemplates`): the f64 and f32
// variants of a kernel are written once.
//
//   src/core/wasm/tensorKernels.wat  ->  src/core/wasm/tensorKernelsBinary.ts  (TENSOR_KERNELS_WASM)
//   src/core/wasm/dragKernels.wat    ->  src/core/wasm/dragKernelsBinary.ts    (DRAG_KERNELS_WASM)
//   src/core/wasm/volumeKernels.wat  ->  src/core/wasm/volumeKernelsBinary.ts  (VOLUME_KERNELS_WASM)
//   src/core/wasm/mvcKernels.wat     ->  src/core/wasm/mvcKernelsBinary.ts     (MVC_KERNELS_WASM)
//   src/core/wasm/greenKernels.wat   ->  src/core/wasm/greenKernelsBinary.ts   (GREEN_KERNELS_WASM)
//
//   npm run build:wasm                       (all modules)
//   node scripts/build-wasm.mjs drag         (only those whose .wat name contains an argument)
//
// `compileTensorKernels()` / `compileDragKernels()` are exported so the tests can rebuild in
// memory and check that the committed binaries are up to date with the .wat files.
import { readFile, writeFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const WAT_PATH = path.join(root, 'src/core/wasm/tensorKernels.wat');
export const BINARY_TS_PATH = path.join(root, 'src/core/wasm/tensorKernelsBinary.ts');
export const DRAG_WAT_PATH = path.join(root, 'src/core/wasm/dragKernels.wat');
export const DRAG_BINARY_TS_PATH = path.join(root, 'src/core/wasm/dragKernelsBinary.ts');
export const VOLUME_WAT_PATH = path.join(root, 'src/core/wasm/volumeKernels.wat');
export const VOLUME_BINARY_TS_PATH = path.join(root, 'src/core/wasm/volumeKernelsBinary.ts');
export const MVC_WAT_PATH = path.join(root, 'src/core/wasm/mvcKernels.wat');
export const MVC_BINARY_TS_PATH = path.join(root, 'src/core/wasm/mvcKernelsBinary.ts');
export const GREEN_WAT_PATH = path.join(root, 'src/core/wasm/greenKernels.wat');
export const GREEN_BINARY_TS_PATH = path.join(root, 'src/core/wasm/greenKernelsBinary.ts');

/** The modules this script builds: source .wat, generated .ts and the name of its constant. */
export const MODULES = [
  { wat: WAT_PATH, ts: BINARY_TS_PATH, name: 'TENSOR_KERNELS_WASM' },
  { wat: DRAG_WAT_PATH, ts: DRAG_BINARY_TS_PATH, name: 'DRAG_KERNELS_WASM' },
  { wat: VOLUME_WAT_PATH, ts: VOLUME_BINARY_TS_PATH, name: 'VOLUME_KERNELS_WASM' },
  { wat: MVC_WAT_PATH, ts: MVC_BINARY_TS_PATH, name: 'MVC_KERNELS_WASM' },
  { wat: GREEN_WAT_PATH, ts: GREEN_BINARY_TS_PATH, name: 'GREEN_KERNELS_WASM' },
];

/** The .wat compiled to wasm bytes (fixed-width SIMD only, no debug names: deterministic). */
export async function compileTensorKernels(watPath = WAT_PATH) {
  return compileWat(watPath);
}

/** dragKernels.wat compiled to wasm bytes. */
export async function compileDragKernels(watPath = DRAG_WAT_PATH) {
  return compileWat(watPath);
}

/** Any of the .wat modules compiled to wasm bytes. */
export async function compileWat(watPath) {
  const { default: initWabt } = await import('wabt');
  const wabt = await initWabt();
  const text = expandTemplates(await readFile(watPath, 'utf8'));
  const mod = wabt.parseWat(path.basename(watPath), text, { simd: true });
  try {
    mod.resolveNames();
    mod.validate();
    const { buffer } = mod.toBinary({ log: false, write_debug_names: false });
    return new Uint8Array(buffer);
  } finally {
    mod.destroy();
  }
}

/**
 * The .wat text with its `;; @template NAME P1 P2 ...` / `;; @end` blocks taken out and each
 * `;; @expand NAME v1 | v2 | ...` line replaced by that body, {{Pi}} by vi and {{Pi:x}} by vi with
 * its % replaced by x: one source for the f64 and f32 variants of a kernel (see tensorKernels.wat).
 */
export function expandTemplates(text) {
  const templates = new Map();
  const out = [];
  const lines = text.split('\n');
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    const template = /^\s*;; @template (\w+)((?: \w+)*)\s*$/.exec(line);
    if (template) {
      const end = lines.findIndex((l, j) => j > i && /^\s*;; @end\s*$/.test(l));
      if (end < 0) throw new Error(`@template ${template[1]} (line ${i + 1}) has no ;; @end`);
      templates.set(template[1], { params: template[2].trim().split(/\s+/), body: lines.slice(i + 1, end).join('\n') });
      i = end;
      continue;
    }
    const use = /^\s*;; @expand (\w+)(.*)$/.exec(line);
    if (!use) { out.push(line); continue; }
    const t = templates.get(use[1]);
    if (!t) throw new Error(`@expand ${use[1]} (line ${i + 1}) before its @template`);
    const values = use[2].split('|').map((v) => v.trim());
    if (values.length !== t.params.length) throw new Error(`@expand ${use[1]} (line ${i + 1}): ${values.length} values for ${t.params.length} parameters`);
    const env = new Map(t.params.map((p, k) => [p, values[k]]));
    out.push(t.body.replace(/\{\{(\w+)(?::(.*?))?\}\}/g, (_, name, arg) => {
      if (!env.has(name)) throw new Error(`@expand ${use[1]} (line ${i + 1}): no parameter ${name}`);
      const value = env.get(name);
      return arg === undefined ? value : value.replaceAll('%', arg);
    }));
  }
  return out.join('\n');
}

/** Source text of the generated module for these bytes (of MODULES[0] unless told). */
export function binaryModuleSource(bytes, module = MODULES[0]) {
  const base64 = Buffer.from(bytes).toString('base64');
  const wat = path.relative(root, module.wat).split(path.sep).join('/');
  return (
    `// Generated by scripts/build-wasm.mjs from ${wat}. Do not edit;\n` +
    '// run `npm run build:wasm` after changing the .wat.\n' +
    `export const ${module.name} = '${base64}';\n`
  );
}

/** binaryModuleSource for volumeKernels.wat. */
export function volumeBinaryModuleSource(bytes) {
  return binaryModuleSource(bytes, MODULES[2]);
}

/** binaryModuleSource for mvcKernels.wat. */
export function mvcBinaryModuleSource(bytes) {
  return binaryModuleSource(bytes, MODULES[3]);
}

/** binaryModuleSource for greenKernels.wat. */
export function greenBinaryModuleSource(bytes) {
  return binaryModuleSource(bytes, MODULES[4]);
}

/** binaryModuleSource for dragKernels.wat. */
export function dragBinaryModuleSource(bytes) {
  return binaryModuleSource(bytes, MODULES[1]);
}

async function main() {
  const only = process.argv.slice(2);
  for (const module of MODULES) {
    if (only.length && !only.some((name) => path.basename(module.wat).includes(name))) continue;
    const bytes = await compileWat(module.wat);
    if (!WebAssembly.validate(bytes)) throw new Error(`wabt produced a module this Node cannot validate (${module.wat})`);
    await writeFile(module.ts, binaryModuleSource(bytes, module));
    console.log(`wrote ${path.relative(root, module.ts)} (${bytes.length} bytes of wasm)`);
  }
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  main().catch((err) => {
    console.error(err instanceof Error ? err.message : err);
    process.exit(1);
  });
}
