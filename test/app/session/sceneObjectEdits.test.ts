import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import type { SceneObjectEntry } from '../../../src/app/document/document.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';
import type { SceneModel, SceneObject } from '../../../src/app/model/sceneModel.js';
import { SceneObjects } from '../../../src/app/session/sceneObjectEdits.js';

/** A scene of `names` (builtins at the origin, 2 across: the rest points ±1 on x), and what the loader was asked. */
function host(names: string[]) {
  const asked: { entries: readonly SceneObjectEntry[]; label: string }[] = [];
  const commits: string[] = [];
  const object = (name: string, i: number): SceneObject => ({
    id: `o${i + 1}`, ref: { kind: 'builtin', name }, name, holder: new THREE.Group(), content: new THREE.Group(), offset: [0, 0, 0], meshCount: 1,
  });
  const model = {
    objects: names.map(object),
    deformer: { restPositionArrays: () => [new Float32Array([-1, 0, 0, 1, 0, 0])] },
  } as unknown as SceneModel;
  const events = createEditorEvents();
  const edits = new SceneObjects({
    run: (job) => Promise.resolve(job()),
    loader: { changeObjects: (entries, label) => { asked.push({ entries, label }); return Promise.resolve(true); } },
    model: () => model,
    commit: (label) => commits.push(label),
  }, events);
  return { edits, asked, commits, model };
}

describe('SceneObjects (the outliner\'s edits)', () => {
  it('adds a built-in beside the scene (a new id, selected), a file where it is', async () => {
    const { edits, asked } = host(['teapot']);
    await edits.add({ kind: 'builtin', name: 'sphere' });
    expect(asked[0]!.label).toBe('Add object');
    expect(asked[0]!.entries.map((e) => [e.id, e.ref.name, e.visible, e.offset])).toEqual([
      ['o1', 'teapot', true, undefined], ['o2', 'sphere', true, [1 + 0.3 + 1, 0, 0]],
    ]);
    expect(edits.selected).toEqual(['o2']);
    await edits.add({ kind: 'file', name: 'a.obj', bytes: new ArrayBuffer(1) });
    expect(asked[1]!.entries.at(-1)!.offset).toBeUndefined();
  });

  it('removes an object as one step, but never the last one', async () => {
    const { edits, asked } = host(['teapot', 'box']);
    await edits.remove('o1');
    expect(asked.map((a) => [a.label, a.entries.map((e) => e.id)])).toEqual([['Remove object', ['o2']]]);
    const single = host(['teapot']);
    await single.edits.remove('o1');
    expect(single.asked).toEqual([]);
  });

  it('shows and hides as undo steps; selection is click / extend, in scene order, not a step', async () => {
    const { edits, commits, model } = host(['teapot', 'box', 'bunny']);
    edits.setVisible('o2', false);
    await Promise.resolve();
    expect(model.objects[1]!.holder.visible).toBe(false);
    expect(commits).toEqual(['Hide box']);
    edits.setVisible('o2', false); // no change: no step
    await Promise.resolve();
    expect(commits).toEqual(['Hide box']);
    edits.select('o3');
    edits.select('o1', true);
    expect(edits.selected).toEqual(['o1', 'o3']);
    edits.select('o3', true);
    expect(edits.selected).toEqual(['o1']);
    edits.select('o2');
    expect(edits.selected).toEqual(['o2']);
    expect(edits.rows().map((r) => [r.name, r.visible, r.selected])).toEqual([['teapot', true, false], ['box', false, true], ['bunny', true, false]]);
    expect(commits).toEqual(['Hide box']);
  });
});
