// An imported file exported from the page (Chromium, the built bundle) is `ffd deform` with the
// editor's saved lattice, byte for byte: the editor's export goes through src/io.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { FIXTURES, screenshot, editorPerScenario } from './harness.js';
import { download, hook, waitForModelChange } from './editorDriver.js';
import { runCli, withTempDir } from '../cli/cliHarness.js';
import { writeFile } from 'node:fs/promises';

vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

describe('export of an imported file', () => {
  it('OBJ, PLY, STL and GLB imports export the bytes ffd deform writes with the saved lattice', async () => {
    await withEditor(async ({ page }) => {
      for (const [file, button] of [['icosphere.obj', 'OBJ'], ['cylinder.ply', 'PLY'], ['cone-binary.stl', 'STL'], ['two-meshes.glb', 'GLB']]) {
        const before = await hook(page, 'modelInfo');
        await page.setInputFiles('#file-input', join(FIXTURES, file));
        await waitForModelChange(page, before);
        await hook(page, 'moveControlPoints', [21, 22], [0.2, -0.15, 0.1]);
        const exported = await download(page, `Export ${button}`);
        const saved = await download(page, 'Save lattice');
        await withTempDir(async (dir) => {
          const out = join(dir, `out.${button.toLowerCase()}`);
          await writeFile(join(dir, 'saved.json'), saved.bytes);
          const run = await runCli(['deform', '-l', join(dir, 'saved.json'), join(FIXTURES, file), '-o', out]);
          expect(run.code, run.stderr).toBe(0);
          const cli = readFileSync(out);
          expect(Buffer.compare(exported.bytes, cli), `${file}: editor export vs ffd deform`).toBe(0);
          expect(Buffer.compare(exported.bytes, readFileSync(join(FIXTURES, file))), `${file} moved`).not.toBe(0);
        });
      }
      await screenshot(page, 'export-imported');
    });
  });
});
