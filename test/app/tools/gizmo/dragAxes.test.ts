import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { DragAxes, constrainedAxes } from '../../../../src/app/tools/gizmo/dragAxes.js';

/** The drawn segments as [from, to] world points. */
function segments(axes: DragAxes): Array<[THREE.Vector3, THREE.Vector3]> {
  const p = axes.geometry.getAttribute('position');
  const out: Array<[THREE.Vector3, THREE.Vector3]> = [];
  for (let v = axes.geometry.drawRange.start; v < axes.geometry.drawRange.start + axes.geometry.drawRange.count; v += 2) {
    out.push([new THREE.Vector3().fromBufferAttribute(p, v), new THREE.Vector3().fromBufferAttribute(p, v + 1)]);
  }
  return out;
}

describe('constrainedAxes', () => {
  it('lists the single axes a handle constrains to, none for the free handles', () => {
    expect(constrainedAxes('Y')).toEqual(['Y']);
    expect(constrainedAxes('XZ')).toEqual(['X', 'Z']);
    expect(constrainedAxes('YZ')).toEqual(['Y', 'Z']);
    for (const free of ['XYZ', 'XYZE', 'E', null]) expect(constrainedAxes(free)).toEqual([]);
  });
});

describe('DragAxes', () => {
  it('draws one line per constrained axis through the start, along the turned axis, in its colour', () => {
    const axes = new DragAxes();
    const origin = new THREE.Vector3(1, 2, 3);
    const turn = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), Math.PI / 2); // x -> y
    // a camera looking down -z from far away: both axes lie across the view, so they reach `far` each way
    const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 50);
    camera.position.set(1, 2, 100);
    camera.updateMatrixWorld();
    axes.show('XY', origin, turn, camera);
    expect(axes.visible).toBe(true);
    expect(axes.axes).toBe('XY');
    const [x, y] = segments(axes);
    expect(segments(axes)).toHaveLength(2);
    // the middle of each line is the start point, and each reaches `length` to both sides
    for (const [a, b] of [x!, y!]) {
      expect(a.clone().add(b).multiplyScalar(0.5).distanceTo(origin)).toBeLessThan(1e-5);
      expect(a.distanceTo(b)).toBeCloseTo(100, 4);
    }
    const dir = (s: [THREE.Vector3, THREE.Vector3]) => s[1].clone().sub(s[0]).normalize();
    expect(dir(x!).distanceTo(new THREE.Vector3(0, 1, 0))).toBeLessThan(1e-6); // turned x
    expect(dir(y!).distanceTo(new THREE.Vector3(-1, 0, 0))).toBeLessThan(1e-6); // turned y
    const colour = axes.geometry.getAttribute('color');
    expect([colour.getX(0), colour.getY(0), colour.getZ(0)]).toEqual([1, 0, 0]);
    expect([colour.getX(2), colour.getY(2), colour.getZ(2)]).toEqual([0, 1, 0]);
  });

  it('stops an axis pointing at the camera short of its near plane', () => {
    const axes = new DragAxes();
    const camera = new THREE.PerspectiveCamera(40, 1, 0.5, 1000);
    camera.position.set(0, 0, 10);
    camera.updateMatrixWorld();
    axes.show('Z', new THREE.Vector3(0, 0, 0), new THREE.Quaternion(), camera);
    const [[a, b]] = segments(axes) as [[THREE.Vector3, THREE.Vector3]];
    // depth 10 from the camera, near 0.5: the line reaches z = 10 - 0.5 at most, and as far the other way
    expect(Math.max(a.z, b.z)).toBeLessThan(10 - 0.5);
    expect(Math.max(a.z, b.z)).toBeGreaterThan(9);
    expect(a.z + b.z).toBeCloseTo(0, 4);
  });

  it('shows nothing for a free drag, and hides', () => {
    const axes = new DragAxes();
    const camera = new THREE.PerspectiveCamera();
    axes.show('Z', new THREE.Vector3(), new THREE.Quaternion(), camera);
    expect(axes.axes).toBe('Z');
    axes.show('XYZ', new THREE.Vector3(), new THREE.Quaternion(), camera);
    expect(axes.visible).toBe(false);
    expect(axes.axes).toBe('');
    axes.show('X', new THREE.Vector3(), new THREE.Quaternion(), camera);
    axes.hide();
    expect(axes.axes).toBe('');
  });
});
