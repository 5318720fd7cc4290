import type { Page } from 'playwright-core';
import { hook } from './editorDriver.js';

type Vec3 = [number, number, number];

/** Size the editor gives its TransformControls (src/app/tools/gizmo.ts: setSize(0.9)). */
const GIZMO_SIZE = 0.9;
/**
 * TransformControls scales its handles to `distance * 1.9 tan(fov/2) * size / 4` world units, i.e. a
 * fixed share of the viewport height: 1.9/8 * size of it per handle unit (perspective camera, zoom 1).
 */
const HANDLE_UNIT_OF_VIEWPORT = (1.9 / 8) * GIZMO_SIZE;
/** The translate arrows' pickers span 0..0.6 handle units along each axis; aim at their middle first. */
const ALONG_HANDLE = [0.4, 0.3, 0.5, 0.22];

export interface GizmoDragResult {
  axis: 0 | 1 | 2;
  /** Screen point where the press landed. */
  grabbed: [number, number];
  attempts: number;
  before: Vec3;
  after: Vec3;
}

/**
 * Drags control point `index` (already selected, so the gizmo sits on it) by `pixels` along the translate
 * arrow of the axis that is most face-on to the camera, with real mouse events. Screen directions come
 * from neighbouring control points (the rest lattice is axis-aligned). Returns undefined when no press
 * on the handle moved the point.
 */
export async function dragGizmoAxis(
  page: Page, index: number, pixels: number,
  /** Called with the button still down after each try's moves (the try's number, from 1). */
  whileDown?: (attempt: number) => Promise<void>,
): Promise<GizmoDragResult | undefined> {
  const counts = JSON.parse(await hook(page, 'latticeJson')).counts as Vec3;
  const canvas = await page.locator('canvas').first().boundingBox();
  if (!canvas) throw new Error('no canvas on the page');
  for (let attempt = 0; attempt < ALONG_HANDLE.length; attempt++) {
    const directions = await axisScreenDirections(page, index, counts);
    // Foreshortening: for three orthonormal axes the squared perpendicular parts sum to 2.
    const k = Math.sqrt(directions.reduce((s, d) => s + d.pixelsPerUnit ** 2, 0) / 2);
    const axis = ([0, 1, 2] as const).reduce((best, a) => (directions[a].pixelsPerUnit > directions[best].pixelsPerUnit ? a : best), 0);
    const { dir, pixelsPerUnit } = directions[axis];
    const along = ALONG_HANDLE[attempt] * HANDLE_UNIT_OF_VIEWPORT * canvas.height * Math.min(1, pixelsPerUnit / k);
    const [px, py] = await hook(page, 'controlPointToScreen', index);
    const grab: [number, number] = [px + dir[0] * along, py + dir[1] * along];
    const before = await hook(page, 'controlPoint', index);
    await page.mouse.move(grab[0], grab[1], { steps: 3 });
    await page.mouse.down();
    await page.mouse.move(grab[0] + dir[0] * pixels, grab[1] + dir[1] * pixels, { steps: 12 });
    await whileDown?.(attempt + 1);
    await page.mouse.up();
    const after = await hook(page, 'controlPoint', index);
    const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
    if (moved > 1e-6) return { axis, grabbed: grab, attempts: attempt + 1, before, after };
    // A miss may have orbited the camera or cleared the selection: reselect before the next try.
    const selection = await hook(page, 'selection');
    if (!selection.includes(index)) {
      const [sx, sy] = await hook(page, 'controlPointToScreen', index);
      await page.mouse.click(sx, sy);
    }
  }
  return undefined;
}

async function axisScreenDirections(page: Page, index: number, counts: Vec3): Promise<{ dir: [number, number]; pixelsPerUnit: number }[]> {
  const [nx, ny, nz] = counts;
  const k = index % nz, j = Math.floor(index / nz) % ny, i = Math.floor(index / (ny * nz));
  const strides = [ny * nz, nz, 1];
  const coords = [i, j, k];
  const sizes = [nx, ny, nz];
  const p = await hook(page, 'controlPoint', index);
  const s = await hook(page, 'controlPointToScreen', index);
  const result: { dir: [number, number]; pixelsPerUnit: number }[] = [];
  for (let a = 0; a < 3; a++) {
    const sign = coords[a] + 1 < sizes[a] ? 1 : -1; // step toward +axis when possible
    const q = index + sign * strides[a];
    const qp = await hook(page, 'controlPoint', q);
    const qs = await hook(page, 'controlPointToScreen', q);
    const world = Math.abs(qp[a] - p[a]) || 1e-9;
    const dx = (qs[0] - s[0]) * sign, dy = (qs[1] - s[1]) * sign;
    const length = Math.hypot(dx, dy) || 1e-9;
    result.push({ dir: [dx / length, dy / length], pixelsPerUnit: length / world });
  }
  return result;
}
