import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { describe, expect, it } from 'vitest';
import { GizmoTrim, type TransformControlsParts } from '../../../src/app/tools/gizmoTrim.js';

function controls() {
  const c = new TransformControls(new THREE.PerspectiveCamera());
  const parts = c as unknown as TransformControlsParts;
  const g = parts._gizmo;
  const snapshot = () => ({
    groups: [...g.children],
    children: new Map(['translate', 'rotate', 'scale'].flatMap((m) => [g.gizmo[m]!, g.picker[m]!, g.helper[m]!]).map((o) => [o, [...o.children]])),
  });
  return { c, parts, g, all: snapshot() };
}

describe('GizmoTrim', () => {
  it('hangs only the current mode\'s groups under the gizmo, in three\'s order', () => {
    const { parts, g } = controls();
    const trim = new GizmoTrim(parts, 'translate');
    expect(g.children).toEqual([g.gizmo.translate, g.picker.translate, g.helper.translate]);
    trim.showMode('rotate');
    expect(g.children).toEqual([g.gizmo.rotate, g.picker.rotate, g.helper.rotate]);
    expect(trim.handleCount('rotate')).toBe(g.gizmo.rotate!.children.length);
    expect(trim.handleCount('translate')).toBe(0); // not in the scene
  });

  it('keeps only the dragged handle and its axis line during a drag, and puts every child back in order', () => {
    const { parts, g, all } = controls();
    const trim = new GizmoTrim(parts, 'translate');
    const full = trim.handleCount('translate');
    trim.begin('translate', 'Y');
    expect(g.gizmo.translate!.children.length).toBeGreaterThan(0);
    expect(g.gizmo.translate!.children.every((o) => o.name === 'Y')).toBe(true);
    expect(g.picker.translate!.children).toEqual([]);
    expect(g.helper.translate!.children.map((o) => o.name)).toEqual(['Y']);
    expect(trim.handleCount('translate')).toBeLessThan(full);
    trim.end();
    for (const [group, children] of all.children) expect(group.children).toEqual(children);
    for (const child of g.gizmo.translate!.children) expect(child.parent).toBe(g.gizmo.translate);

    // a plane handle keeps its two axes highlighted; rotate keeps its axis line
    trim.begin('translate', 'XY');
    expect(new Set(g.gizmo.translate!.children.map((o) => o.name))).toEqual(new Set(['XY', 'X', 'Y']));
    trim.end();
    trim.showMode('rotate');
    trim.begin('rotate', 'Z');
    expect(g.gizmo.rotate!.children.every((o) => o.name === 'Z')).toBe(true);
    expect(g.helper.rotate!.children.map((o) => o.name)).toEqual(['AXIS']);
    trim.end();
    for (const [group, children] of all.children) expect(group.children).toEqual(children);
  });

  it('does nothing for a drag without an axis, and end() twice is harmless', () => {
    const { parts, all } = controls();
    const trim = new GizmoTrim(parts, 'scale');
    trim.begin('scale', null);
    trim.end();
    trim.end();
    for (const [group, children] of all.children) expect(group.children).toEqual(children);
  });
});
