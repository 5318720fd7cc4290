import { describe, expect, it } from 'vitest';
import type { TransformControls } from 'three/addons/controls/TransformControls.js';
import { readPointerOncePerDrag } from '../../../../src/app/tools/gizmo/gizmoPointer.js';

type Reader = { _getPointer: (e: Partial<PointerEvent>) => { x: number; y: number; button: number } };

describe('readPointerOncePerDrag', () => {
  it('maps the pointer to normalized device coordinates, reading the layout once per drag', () => {
    let reads = 0;
    let left = 100;
    const canvas = { getBoundingClientRect: () => { reads++; return { left, top: 50, width: 400, height: 200 } as DOMRect; } } as unknown as HTMLElement;
    const controls = { dragging: false } as unknown as TransformControls;
    readPointerOncePerDrag(controls, canvas);
    const read = (controls as unknown as Reader)._getPointer;
    // hovering: every event reads the layout (the canvas may have moved between them)
    expect(read({ type: 'pointermove', clientX: 300, clientY: 150, button: -1 })).toEqual({ x: 0, y: 0, button: -1 });
    expect(read({ type: 'pointermove', clientX: 100, clientY: 50, button: -1 })).toEqual({ x: -1, y: 1, button: -1 });
    expect(reads).toBe(2);
    // the press reads it; the drag's moves and release reuse it
    left = 0;
    expect(read({ type: 'pointerdown', clientX: 400, clientY: 250, button: 0 })).toEqual({ x: 1, y: -1, button: 0 });
    (controls as { dragging: boolean }).dragging = true;
    left = 999; // a layout change mid-drag is not seen: nothing on the page moves the canvas during a drag
    expect(read({ type: 'pointermove', clientX: 200, clientY: 150, button: -1 })).toEqual({ x: 0, y: 0, button: -1 });
    read({ type: 'pointerup', clientX: 200, clientY: 150, button: 0 });
    expect(reads).toBe(3);
  });
});
