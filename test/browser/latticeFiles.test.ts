// PyGeM .prm lattice files in the editor (issue item 20, part 2): Load lattice… and a dropped file read
// .prm by its name, "Save .prm" writes one, and a lattice a .prm cannot hold is refused with what it would lose.
import { describe, expect, it, vi } from 'vitest';
import type { Download, Page } from 'playwright-core';
import { screenshot, editorPerScenario } from './harness.js';
import { download, hook, waitForMessage } from './editorDriver.js';
import { parseLattice, parsePrm, stringifyLattice, type Lattice } from '../../src/core/index.js';
import { renderPrm } from '../core/prm/prmStyles.js';
import { PYGEM_CASES } from '../core/prm/prmCases.js';

vi.setConfig({ testTimeout: 180_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = a.length === b.length ? 0 : Infinity;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
  return m;
}

async function editorLattice(page: Page): Promise<Lattice> {
  return parseLattice(await hook(page, 'latticeJson'));
}

/** Drops a text file on the page as a person drags one in. */
async function dropFile(page: Page, name: string, text: string): Promise<void> {
  await page.evaluate(([n, t]) => {
    const data = new DataTransfer();
    data.items.add(new File([t], n, { type: 'text/plain' }));
    window.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  }, [name, text] as const);
}

describe('PyGeM .prm lattice files', () => {
  it('Load lattice… and a drop read a .prm onto the model; Save .prm writes one that parses back', async () => {
    await withEditor(async ({ page }) => {
      const text = renderPrm(PYGEM_CASES[1]!.params, 'pygem2');
      await page.setInputFiles('#lattice-input', { name: 'wing.prm', mimeType: 'text/plain', buffer: Buffer.from(text) });
      await waitForMessage(page, /Loaded lattice from wing\.prm/);
      const expected = parsePrm(text, 'wing.prm');
      let live = await editorLattice(page);
      expect(live.counts).toEqual(PYGEM_CASES[1]!.params.n);
      expect(maxDiff(live.points, expected.points)).toBeLessThan(1e-12);
      expect(live.frame).toEqual(expected.frame);
      await screenshot(page, 'prm-01-loaded');

      const saved = await download(page, 'Save .prm');
      expect(saved.name).toBe('lattice.prm');
      const back = parsePrm(saved.bytes.toString('utf8'), 'lattice.prm');
      expect(back.counts).toEqual(live.counts);
      const size = Math.max(...PYGEM_CASES[1]!.params.length.map(Math.abs));
      expect(maxDiff(back.points, live.points)).toBeLessThan(1e-9 * size);
      await waitForMessage(page, /Saved lattice\.prm/);

      const dropped = renderPrm(PYGEM_CASES[0]!.params, 'pygem1-tabs');
      await dropFile(page, 'iges.prm', dropped);
      await waitForMessage(page, /Loaded lattice from iges\.prm/);
      live = await editorLattice(page);
      expect(live.counts).toEqual(PYGEM_CASES[0]!.params.n);
      expect(maxDiff(live.points, parsePrm(dropped, 'iges.prm').points)).toBeLessThan(1e-12);
    });
  });

  it('a B-spline lattice saved as .prm is refused naming what would be lost, and downloads nothing', async () => {
    await withEditor(async ({ page }) => {
      const json = JSON.parse(stringifyLattice(await editorLattice(page)));
      json.basis = ['bspline', 'bspline', 'bspline'];
      await page.setInputFiles('#lattice-input', { name: 'spline.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(json)) });
      await waitForMessage(page, /Loaded lattice from spline\.json/);
      const names: string[] = [];
      const onDownload = (d: Download) => { names.push(d.suggestedFilename()); };
      page.on('download', onDownload);
      await page.locator('#toolbar').getByRole('button', { name: 'Save .prm', exact: true }).click();
      const message = await waitForMessage(page, /lattice\.prm: /);
      expect(message.isError).toBe(true);
      expect(message.text).toMatch(/basis \(bspline on x, bspline on y, bspline on z; PyGeM's FFD is Bernstein\)/);
      await screenshot(page, 'prm-02-refused');
      // a download after it: had the .prm been offered, it would have come first
      const json2 = await download(page, 'Save lattice');
      page.off('download', onDownload);
      expect(json2.name).toBe('lattice.json');
      expect(names).toEqual(['lattice.json']);
    });
  });
});
