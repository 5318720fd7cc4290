// Issue 20 (every tool on a shaped lattice's points): mirror editing on a cylinder, θ ↦ −θ on the same
// ring and layer. A control point dragged by mouse with the gizmo puts its counterpart at the mirrored place.
import { describe, expect, it, vi } from 'vitest';
import type { Page } from 'playwright-core';
import { parseLattice, worldToLocal, type Vec3 } from '../../src/core/index.js';
import { editorPerScenario, screenshot } from './harness.js';
import { controller, hook } from './editorDriver.js';
import { dragGizmoAxis } from './gizmoDrag.js';
import { inside, latticeScreenBox, panelBox } from './measure.js';

vi.setConfig({ testTimeout: 300_000, hookTimeout: 180_000 });

const withEditor = editorPerScenario();

/** An outer-ring point off the mirror plane (not on the θ = 0 or θ = π spoke), far from the centre and clear of the panel. */
async function outerPoint(page: Page, [nx, ny, nz]: number[]): Promise<number> {
  const box = await latticeScreenBox(page);
  const panel = await panelBox(page);
  let best = -1, bestDistance = -1;
  for (let j = 1; j < ny!; j++) for (const k of [0, nz! - 1]) {
    if (2 * j === ny) continue;
    const q = ((nx! - 1) * ny! + j) * nz! + k;
    const p = await hook(page, 'controlPointToScreen', q);
    if (panel && inside(p, { x: panel.x - 30, y: panel.y - 30, width: panel.width + 60, height: panel.height + 60 })) continue;
    const d = Math.hypot(p[0] - box.centre[0], p[1] - box.centre[1]);
    if (d > bestDistance) { best = q; bestDistance = d; }
  }
  return best;
}

describe('mirror editing on a cylinder', () => {
  it('a gizmo drag of one point puts its counterpart at θ ↦ −θ on the same ring and layer', async () => {
    await withEditor(async ({ page }) => {
      await (await controller(page, 'shape', 'Lattice')).locator('select').selectOption('cylinder');
      await page.waitForFunction(() => JSON.parse((window as any).__latticework.latticeJson()).shape?.kind === 'cylinder');
      const cyl = parseLattice(await hook(page, 'latticeJson'));
      const counts = [...cyl.counts], frame = cyl.frame;
      const mirror = (await controller(page, 'mirror (M)', 'Selection')).locator('input');
      expect(await mirror.isEnabled(), 'mirror editing is offered on a cylinder').toBe(true);
      await mirror.check();
      expect(await (await controller(page, 'mirror axis', 'Selection')).locator('select').isDisabled(), 'the plane is fixed: no axis to choose').toBe(true);

      const q = await outerPoint(page, counts);
      const [, ny, nz] = counts as [number, number, number];
      const i = Math.floor(q / (ny * nz)), j = Math.floor(q / nz) % ny, k = q % nz;
      const partner = (i * ny + (ny - j) % ny) * nz + k;
      const [x, y] = await hook(page, 'controlPointToScreen', q);
      await page.mouse.click(x, y);
      await page.waitForFunction((n) => { const s = (window as any).__latticework.selection(); return s.length === 1 && s[0] === n; }, q, { polling: 50 });
      const partnerBefore = await hook(page, 'controlPoint', partner);
      const drag = await dragGizmoAxis(page, q, 70);
      expect(drag, 'no press on a gizmo arrow moved the point').toBeDefined();
      const moved = await hook(page, 'controlPoint', q), got = await hook(page, 'controlPoint', partner);
      expect(Math.hypot(...[0, 1, 2].map((d) => got[d]! - partnerBefore[d]!)), 'the counterpart moved').toBeGreaterThan(1e-3);
      // in frame units (a, b, c) the counterpart is (a, −b, c)
      const a = worldToLocal(frame, moved as Vec3), b = worldToLocal(frame, got as Vec3);
      const size = Math.hypot(...frame.axes[0]);
      expect(Math.abs(b[0] - a[0]) + Math.abs(b[1] + a[1]) + Math.abs(b[2] - a[2])).toBeLessThan(1e-9 * size);
      await screenshot(page, 'shaped-mirror-01-cylinder');
    });
  });
});
