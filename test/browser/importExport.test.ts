// Scenarios 6-8 and 10: import each format through the file input, reject a corrupt file without losing
// the model, export each format and re-parse it in node, and re-apply a saved lattice with the core.
import { join } from 'node:path';
import { describe, expect, it, vi } from 'vitest';
import { FIXTURES, screenshot, editorPerScenario } from './harness.js';
import { bytesOf, download, hook, snapshot, waitForMessage, waitForModelChange } from './editorDriver.js';
import { decodePng, pixelStats } from './png.js';
import { latticeScreenBox, sizeOf } from './measure.js';
import { maxAbsDifference, meshWorldPositions, unmatched, bounds } from '../assets/pointSets.js';
import { installNodeShims } from '../assets/nodeShims.js';
import { importModel } from '../../src/app/import/importModel.js';
import { createBuiltinModel, type BuiltinModelName } from '../../src/app/assets/builtinModels.js';
import { parseLattice } from '../../src/core/index.js';

installNodeShims();

// Software WebGL on a loaded 2-core machine: each scenario gets minutes, not the default 30 s.
vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

const IMPORTS: { file: string; vertices: number; meshes: number }[] = [
  { file: 'icosphere.obj', vertices: 540, meshes: 1 },
  { file: 'torus-ascii.stl', vertices: 960, meshes: 1 },
  { file: 'cone-binary.stl', vertices: 576, meshes: 1 },
  { file: 'cylinder.ply', vertices: 229, meshes: 1 },
  { file: 'two-meshes.glb', vertices: 6 * 25 + 17 * 11, meshes: 2 },
];

describe('import', () => {
  it('6. each format through the file input replaces the model and renders it (one page, in sequence)', async () => {
    await withEditor(async ({ page }) => {
      for (const { file, vertices, meshes } of IMPORTS) {
        const before = await hook(page, 'modelInfo');
        await page.setInputFiles('#file-input', join(FIXTURES, file));
        await waitForModelChange(page, before);
        const info = await hook(page, 'modelInfo');
        expect(info.name, file).toContain(file.replace(/\.[^.]+$/, ''));
        expect({ vertices: info.vertices, meshes: info.meshes }, file).toEqual({ vertices, meshes });
        const image = decodePng(await screenshot(page, `06-import-${file.replace('.', '-')}`));
        const drawn = pixelStats(image, await latticeScreenBox(page));
        expect(drawn.fraction, `${file}: share of the lattice box drawn`).toBeGreaterThan(0.1);
        expect(drawn.shades, `${file}: shading`).toBeGreaterThan(20);
        const deformed = await hook(page, 'deformedPositions');
        expect(deformed.length).toBe(3 * vertices);
      }
    });
  });

  it('7. a corrupt file shows an error naming it and keeps the previous model and lattice', async () => {
    await withEditor(async ({ page }) => {
      await hook(page, 'moveControlPoints', [21], [0.2, 0.2, 0.2]);
      const before = await snapshot(page);
      for (const file of ['corrupt.glb', 'nan-vertices.obj']) {
        await page.setInputFiles('#file-input', join(FIXTURES, file));
        const message = await waitForMessage(page, new RegExp(file.replace('.', '\\.')));
        expect(message.isError, `#message has class "error" for ${file}`).toBe(true);
        expect(await page.locator('#message').getAttribute('role')).toBe('status');
        const after = await snapshot(page);
        expect(after.info).toEqual(before.info);
        expect(after.lattice).toBe(before.lattice);
        expect(maxAbsDifference(after.positions, before.positions)).toBe(0);
      }
      await screenshot(page, '07-corrupt-file');
    });
  });
});

describe('lattice files', () => {
  it('7b. a broken or oversized lattice file shows an error naming the file and keeps the lattice', async () => {
    await withEditor(async ({ page }) => {
      await hook(page, 'moveControlPoints', [21], [0.2, 0.2, 0.2]);
      const before = await snapshot(page);
      const good = JSON.parse(before.lattice);
      const big = { ...good, counts: [20, 4, 4], points: Array.from({ length: 20 * 16 }, () => [0, 0, 0]) };
      const cases: [string, string, RegExp][] = [
        ['bad.json', '{ "format": "latticework/lattice", ', /bad\.json: not valid JSON/],
        ['wrong.json', JSON.stringify({ ...good, version: 7 }), /wrong\.json: version/],
        ['huge.json', JSON.stringify(big), /huge\.json: counts\[0\] is 20; the editor edits up to 16/],
      ];
      for (const [name, text, expected] of cases) {
        await page.setInputFiles('#lattice-input', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
        const message = await waitForMessage(page, expected);
        expect(message.isError, name).toBe(true);
        const after = await snapshot(page);
        expect(after.lattice, name).toBe(before.lattice);
        expect(maxAbsDifference(after.positions, before.positions), name).toBe(0);
      }
      // and a good one is applied
      const moved = { ...good, points: good.points.map((p: number[], i: number) => (i === 5 ? [p[0] + 0.3, p[1], p[2]] : p)) };
      await page.setInputFiles('#lattice-input', { name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(moved)) });
      await waitForMessage(page, /Loaded lattice from good\.json/);
      const loaded = parseLattice(await hook(page, 'latticeJson'));
      expect(loaded.getPoint(5)[0]).toBeCloseTo(moved.points[5][0], 12);
    });
  });
});

describe('export', () => {
  it('8. OBJ, STL, PLY and GLB downloads re-parse to the deformed vertices', async () => {
    await withEditor(async ({ page }) => {
      await hook(page, 'moveControlPoints', [21, 42], [0.4, 0.3, -0.25]);
      const deformed = await hook(page, 'deformedPositions');
      const tolerance = 1e-4 * sizeOf(deformed);
      for (const format of ['OBJ', 'STL', 'PLY', 'GLB']) {
        const file = await download(page, `Export ${format}`);
        expect(file.name.toLowerCase().endsWith(`.${format.toLowerCase()}`), file.name).toBe(true);
        const parsed = meshWorldPositions(await importModel(file.name, bytesOf(file.bytes)));
        // Exporters may de-index (STL) or reorder, so compare as point sets plus bounds.
        expect(unmatched(deformed, parsed, tolerance), `${format}: editor vertices missing from the file`).toBe(0);
        expect(unmatched(parsed, deformed, tolerance), `${format}: file vertices the editor does not have`).toBe(0);
        const a = bounds(deformed), b = bounds(parsed);
        expect(maxAbsDifference([...a.min, ...a.max], [...b.min, ...b.max])).toBeLessThanOrEqual(tolerance);
        if (format === 'PLY' || format === 'GLB') expect(parsed.length, `${format} vertex count`).toBe(deformed.length);
        // OBJLoader and STL de-index into triangle soup; an OBJ file still lists each vertex once.
        if (format === 'OBJ') expect(3 * (file.bytes.toString('utf8').match(/^v /gm) ?? []).length, 'OBJ v records').toBe(deformed.length);
        if (format === 'STL') expect(parsed.length % 9, 'STL holds whole triangles').toBe(0);
      }
      await screenshot(page, '08-exported');
    });
  });

  it('8b. a GLB exported with x-ray, wireframe and volume colours on keeps the model\'s own materials', async () => {
    await withEditor(async ({ page }) => {
      await hook(page, 'moveControlPoints', [21], [0.3, 0.3, 0]);
      await page.locator('.lil-title', { hasText: 'View' }).first().click();
      await page.getByRole('button', { name: 'x-ray' }).click();
      for (const label of ['wireframe', 'volume colours']) {
        await page.locator('.lil-controller').filter({ hasText: label }).first().locator('input[type=checkbox]').check();
      }
      const file = await download(page, 'Export GLB');
      const root = await importModel(file.name, bytesOf(file.bytes));
      const materials: { opacity: number; transparent: boolean; wireframe: boolean; vertexColors: boolean }[] = [];
      root.traverse((o) => {
        const mesh = o as { isMesh?: boolean; material?: { opacity: number; transparent: boolean; wireframe: boolean; vertexColors: boolean } };
        if (mesh.isMesh && mesh.material) materials.push(mesh.material);
      });
      expect(materials.length).toBeGreaterThan(0);
      for (const m of materials) {
        expect(m.opacity).toBe(1);
        expect(m.transparent).toBe(false);
        expect(m.vertexColors).toBe(false);
      }
      // and the view is back on after the export
      const opacity = await page.locator('.lil-controller').filter({ hasText: 'opacity' }).first().locator('input').last().inputValue();
      expect(Number(opacity)).toBeLessThan(1);
    });
  });

  it('10. the saved lattice file, applied by the core to the rest model, reproduces the editor mesh', async () => {
    await withEditor(async ({ page }) => {
      const name: BuiltinModelName = 'box';
      await hook(page, 'setModel', name);
      await hook(page, 'moveControlPoints', [0, 21, 63], [0.3, -0.2, 0.4]);
      const file = await download(page, 'Save lattice');
      const lattice = parseLattice(file.bytes.toString('utf8'), file.name);
      expect(lattice.count).toBe(await hook(page, 'controlPointCount'));
      const rest = meshWorldPositions(createBuiltinModel(name));
      const applied: number[] = [];
      for (let i = 0; i < rest.length; i += 3) applied.push(...lattice.evaluate([rest[i], rest[i + 1], rest[i + 2]]));
      const deformed = await hook(page, 'deformedPositions');
      expect(deformed.length).toBe(applied.length);
      expect(maxAbsDifference(applied, deformed)).toBeLessThanOrEqual(1e-4 * sizeOf(applied));
      expect(maxAbsDifference(applied, rest), 'the saved lattice is deformed').toBeGreaterThan(1e-2);
    });
  });
});
