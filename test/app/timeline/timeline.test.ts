import { describe, expect, it } from 'vitest';
import { applyPoseAt, createAnimation, Lattice, parseAnimation, poseAt, resampleLattice, type LatticeAnimation } from '../../../src/core/index.js';
import { Timeline } from '../../../src/app/timeline/timeline.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';

function setup() {
  const live = { lattice: new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2] }) };
  const log = { commits: [] as string[], status: [] as string[], warnings: [] as string[], errors: [] as string[], posed: 0 };
  const events = createEditorEvents();
  events.on('status', (t) => log.status.push(t));
  events.on('error', (t) => log.errors.push(t));
  events.on('warning', (t) => log.warnings.push(t));
  const timeline = new Timeline({
    lattice: () => live.lattice,
    posed: () => { log.posed++; },
    commit: (label) => log.commits.push(label),
    busy: () => false,
  }, events);
  const nudge = (i: number, dy: number) => {
    const [x, y, z] = live.lattice.getPoint(i);
    live.lattice.setPoint(i, [x, y + dy, z]);
  };
  return { live, log, timeline, nudge, events };
}

describe('Timeline', () => {
  it('every point edit announced on the hub (pointsEdited) reaches it: on a key it edits the key, between keys it warns', () => {
    const { live, log, timeline, nudge, events } = setup();
    timeline.setKey();
    timeline.setTime(1);
    timeline.setKey();
    timeline.setTime(1);
    nudge(2, 0.3);
    events.emit('pointsEdited');
    expect(Array.from(timeline.animation!.keys[1]!.points)).toEqual(Array.from(live.lattice.points));
    timeline.setTime(0.5);
    nudge(2, 0.3);
    events.emit('pointsEdited');
    expect(timeline.animation!.keys).toHaveLength(2);
    expect(log.warnings).toHaveLength(1);
    expect(log.warnings[0]).toMatch(/^Not keyed: the playhead is between keys/);
  });

  it('K keys the live lattice at the playhead (snapped to a frame), one undo step each', () => {
    const { live, log, timeline, nudge } = setup();
    timeline.setKey();
    timeline.time = 1.01; // not on a frame: the key goes on frame 24
    nudge(7, 0.5);
    timeline.setKey();
    expect(timeline.animation!.keys.map((k) => k.time)).toEqual([0, 1]);
    expect(Array.from(timeline.animation!.keys[1]!.points)).toEqual(Array.from(live.lattice.points));
    expect(log.commits).toEqual(['Set key', 'Set key']);
  });

  it('an edit on a key edits that key; between keys it is shown, reported, and discarded by a scrub', () => {
    const { live, log, timeline, nudge } = setup();
    timeline.setKey();
    timeline.setTime(1);
    nudge(7, 0.5);
    timeline.setKey();
    timeline.setTime(0);
    nudge(3, 0.2);
    timeline.edited();
    expect(timeline.animation!.keys[0]!.points[3 * 3 + 1]).toBeCloseTo(live.lattice.points[3 * 3 + 1]!, 15);

    timeline.setTime(0.5);
    const before = Array.from(live.lattice.points);
    nudge(1, 0.4);
    timeline.edited();
    expect(timeline.animation!.keys).toHaveLength(2);
    expect(log.warnings.at(-1)).toMatch(/Not keyed/);
    timeline.setTime(0.5); // a scrub puts the animation's pose back
    expect(Array.from(live.lattice.points)).toEqual(before);

    timeline.autoKey = true;
    nudge(1, 0.4);
    timeline.edited();
    expect(timeline.animation!.keys.map((k) => k.time)).toEqual([0, 0.5, 1]);
  });

  it('scrubbing writes poseAt into the live lattice', () => {
    const { live, timeline, nudge } = setup();
    timeline.setKey();
    timeline.setTime(2);
    nudge(0, 1);
    nudge(5, -1);
    timeline.setKey();
    timeline.setTime(0.75);
    expect(Array.from(live.lattice.points)).toEqual(Array.from(poseAt(timeline.animation!, 0.75).points));
  });

  it('moves, refuses landing on a key, deletes; deleting the last key leaves no animation', () => {
    const { log, timeline, nudge } = setup();
    timeline.setKey();
    timeline.setTime(1);
    nudge(2, 0.3);
    timeline.setKey();
    timeline.moveKey(1, 1.5);
    expect(timeline.animation!.keys.map((k) => k.time)).toEqual([0, 1.5]);
    timeline.moveKey(1, 0);
    expect(log.errors.at(-1)).toMatch(/Move key/);
    timeline.deleteKey(0);
    expect(timeline.animation!.keys.map((k) => k.time)).toEqual([1.5]);
    timeline.deleteKey(0);
    expect(timeline.animation).toBeNull();
    expect(timeline.documentText()).toBeUndefined();
    expect(log.commits).toEqual(['Set key', 'Set key', 'Move key', 'Delete key', 'Delete key']);
  });

  it('plays from the first key and loops; ticks pose the lattice', () => {
    const { log, timeline, nudge } = setup();
    timeline.play();
    expect(timeline.playing).toBe(false); // nothing to play
    timeline.setKey();
    timeline.setTime(1);
    nudge(2, 0.3);
    timeline.setKey();
    timeline.play();
    expect(timeline.time).toBe(0);
    const posed = log.posed;
    timeline.tick(1000);
    timeline.tick(1600);
    expect(timeline.time).toBeCloseTo(0.6, 12);
    timeline.tick(2200);
    expect(timeline.time).toBeCloseTo(0.2, 12); // looped
    expect(log.posed).toBe(posed + 3);
    expect(timeline.frameMs).toBe(600);
    timeline.togglePlay();
    expect(timeline.playing).toBe(false);
  });

  it('round-trips through the document text; a text that does not parse clears with a message', () => {
    const { log, timeline, nudge } = setup();
    timeline.setKey();
    timeline.setTime(0.5);
    nudge(4, 0.1);
    timeline.setKey();
    const text = timeline.documentText()!;
    expect(parseAnimation(text).keys).toHaveLength(2);
    timeline.deleteKey(1);
    timeline.adoptText(text);
    expect(timeline.animation!.keys.map((k) => k.time)).toEqual([0, 0.5]);
    expect(timeline.documentText()).toBe(text);
    timeline.adoptText('{"format":"latticework/animation"}');
    expect(timeline.animation).toBeNull();
    expect(log.errors.at(-1)).toMatch(/could not be restored/);
  });

  it('follows a structure change (counts): keys resampled', () => {
    const { live, timeline, nudge } = setup();
    timeline.setKey();
    timeline.setTime(1);
    nudge(2, 0.3);
    timeline.setKey();
    live.lattice = resampleLattice(live.lattice, [3, 2, 2]);
    timeline.follow(live.lattice);
    expect(timeline.animation!.shape.counts).toEqual([3, 2, 2]);
    expect(timeline.animation!.keys[1]!.points).toHaveLength(3 * 12);
  });

  it('a same-shape replacement (Reset) on a key resets that key; another shape is followed', () => {
    const { live, timeline, nudge } = setup();
    nudge(2, 0.3);
    timeline.setKey();
    const rest = live.lattice.with({ points: new Lattice({ frame: live.lattice.frame, counts: [2, 2, 2] }).points });
    live.lattice = rest;
    timeline.structureEdited(rest);
    expect(Array.from(timeline.animation!.keys[0]!.points)).toEqual(Array.from(rest.points));
  });

  it('several lattices: the playhead poses each other lattice from its own keys, and plays over all their keys', () => {
    const events = createEditorEvents();
    const active = new Lattice({ frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [2, 2, 2] });
    const other = new Lattice({ frame: { origin: [2, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] }, counts: [3, 2, 2] });
    const bent = other.points.slice();
    bent[4] = 0.7; bent[10] = -0.4;
    const keys: LatticeAnimation = createAnimation({ lattice: other, fps: 24, keys: [{ time: 0.5, points: other.points }, { time: 3, points: bent }] });
    const seen: number[] = [];
    const timeline = new Timeline({
      lattice: () => active, posed: () => {}, commit: () => {}, busy: () => false,
      others: { animations: () => [keys], poseAt: (t) => { seen.push(t); applyPoseAt(other, keys, t); return true; } },
    }, events);
    // the active lattice has no keys: the other one's still play
    timeline.play();
    expect(timeline.playing).toBe(true);
    expect(timeline.time).toBe(0.5);
    timeline.tick(1000);
    timeline.tick(2000);
    expect(timeline.time).toBeCloseTo(1.5, 12);
    expect(Array.from(other.points)).toEqual(Array.from(poseAt(keys, 1.5).points));
    timeline.pause();
    // the active lattice keyed over [0, 1]: the loop spans both animations' keys, [0, 3]
    timeline.setTime(0);
    timeline.setKey();
    timeline.setTime(1);
    timeline.setKey();
    timeline.setTime(2.5);
    expect(Array.from(other.points)).toEqual(Array.from(poseAt(keys, 2.5).points));
    expect(Array.from(active.points)).toEqual(Array.from(poseAt(timeline.animation!, 2.5).points));
    timeline.play();
    expect(timeline.time).toBe(2.5); // inside the range: plays on from the playhead
    timeline.tick(1000);
    timeline.tick(1600);
    expect(timeline.time).toBeCloseTo(0.1, 12); // looped at 3 s back to 0 s
    expect(seen.at(-1)).toBeCloseTo(0.1, 12);
  });
});
