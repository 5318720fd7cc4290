import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { describe, expect, it } from 'vitest';
import { GizmoTrim, type TransformControlsParts } from '../../../../src/app/tools/gizmo/gizmoTrim.js';

describe('GizmoTrim', () => {
  it('hangs only the current mode\'s groups under the gizmo, in three\'s order', () => {
    const parts = new TransformControls(new THREE.PerspectiveCamera()) as unknown as TransformControlsParts;
    const g = parts._gizmo;
    const trim = new GizmoTrim(parts, 'translate');
    expect(g.children).toEqual([g.gizmo.translate, g.picker.translate, g.helper.translate]);
    trim.showMode('rotate');
    expect(g.children).toEqual([g.gizmo.rotate, g.picker.rotate, g.helper.rotate]);
    expect(trim.handleCount('rotate')).toBe(g.gizmo.rotate!.children.length);
    expect(trim.handleCount('translate')).toBe(0); // not in the scene
  });
});
