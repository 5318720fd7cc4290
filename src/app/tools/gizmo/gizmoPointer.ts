import type { TransformControls } from 'three/addons/controls/TransformControls.js';

/** TransformControls' pointer reader, which it calls for every pointer event it handles. */
interface PointerReader {
  _getPointer: (event: PointerEvent) => { x: number; y: number; button: number };
}

/**
 * Replaces TransformControls' pointer reader with one that reads the canvas's place on the page
 * (getBoundingClientRect: a layout flush when anything on the page changed since the last frame, such
 * as the stats text) at most once per drag, at the press, and returns one reused object instead of a
 * new one per event. During a drag the canvas cannot move, so the rect read at the press holds.
 * Three's reader also handles pointer lock and a renderer sub-viewport; the editor uses neither.
 */
export function readPointerOncePerDrag(controls: TransformControls, canvas: HTMLElement): void {
  const pointer = { x: 0, y: 0, button: 0 };
  let rect: DOMRect | null = null;
  (controls as unknown as PointerReader)._getPointer = (event: PointerEvent) => {
    if (rect === null || !controls.dragging || event.type === 'pointerdown') rect = canvas.getBoundingClientRect();
    pointer.x = ((event.clientX - rect.left) / rect.width) * 2 - 1;
    pointer.y = -((event.clientY - rect.top) / rect.height) * 2 + 1;
    pointer.button = event.button;
    return pointer;
  };
}
