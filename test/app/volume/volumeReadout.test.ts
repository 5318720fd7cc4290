import * as THREE from 'three';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { fitLattice, type Lattice } from '../../../src/core/index.js';
import { snapToGrid, type ModelTriangles } from '../../../src/app/volume/modelTriangles.js';
import { VolumeReadout, volumeText, type VolumeNumbers } from '../../../src/app/volume/volumeReadout.js';

function sphereMesh(widthSegments = 32, heightSegments = 16): ModelTriangles {
  const g = new THREE.SphereGeometry(1, widthSegments, heightSegments);
  const rest = new Float32Array(g.getAttribute('position').array as Float32Array);
  return { rest, index: Uint32Array.from(g.index!.array), vertexCount: rest.length / 3, weldedRest: snapToGrid(rest) };
}

// the readout throttles with timers: every test here runs on fake ones
beforeEach(() => { vi.useFakeTimers(); });
afterEach(() => { vi.useRealTimers(); });

describe('volumeText', () => {
  it('shows the volume, its change from rest and the lattice ratio; nothing for an open mesh', () => {
    expect(volumeText({ volume: 1.1, restVolume: 1, closed: true, latticeRatio: 1.05 })).toBe('volume 1.1000 (+10.00%) · lattice vol ×1.050');
    expect(volumeText({ volume: 0.5, restVolume: 1, closed: true, latticeRatio: 1 })).toContain('(−50.00%)');
    expect(volumeText({ volume: NaN, restVolume: NaN, closed: false, latticeRatio: 1 })).toBe('');
    expect(volumeText(null)).toBe('');
  });
});

describe('VolumeReadout', () => {
  it('reads the rest volume under an undeformed lattice, and a scaled volume after an edit (throttled)', () => {
    const mesh = sphereMesh();
    const lattice: Lattice = fitLattice(mesh.rest, { counts: [3, 3, 3] });
    let deformed = new Float32Array(mesh.rest);
    const shown: VolumeNumbers[] = [];
    const r = new VolumeReadout({ deformed: () => deformed, lattice: () => lattice }, (n) => shown.push(n), 100);
    r.setMesh(mesh);
    expect(r.isClosed).toBe(true);
    vi.advanceTimersByTime(150);
    expect(shown).toHaveLength(1);
    expect(shown[0]!.volume).toBeCloseTo(shown[0]!.restVolume, 6);
    expect(shown[0]!.latticeRatio).toBeCloseTo(1, 9);
    // a burst of changes computes once
    deformed = deformed.map((v, i) => (i % 3 === 0 ? 2 * v : v));
    r.changed(); r.changed(); r.changed();
    vi.advanceTimersByTime(150);
    expect(shown).toHaveLength(2);
    expect(shown[1]!.volume / shown[1]!.restVolume).toBeCloseTo(2, 5);
    r.dispose();
  });
});

describe('VolumeReadout on a shaped lattice', () => {
  it('shows the model volume without a lattice ratio (the core has it for boxes only) and throws nothing', () => {
    const mesh = sphereMesh();
    const lattice = fitLattice(mesh.rest, { shape: 'cylinder' });
    const shown: VolumeNumbers[] = [];
    const r = new VolumeReadout({ deformed: () => mesh.rest, lattice: () => lattice }, (n) => shown.push(n), 100);
    r.setMesh(mesh);
    vi.advanceTimersByTime(150);
    expect(shown).toHaveLength(1);
    expect(shown[0]!.latticeRatio).toBeNaN();
    expect(volumeText(shown[0]!)).toMatch(/^volume [0-9.]+ \(\+0\.00%\)$/);
    r.dispose();
  });
});

describe('VolumeReadout on big models', () => {
  it('waits for the running edit to end above the live limit', () => {
    const mesh = sphereMesh(8, 4);
    const rest = mesh.rest;
    const lattice = fitLattice(rest, { counts: [2, 2, 2] });
    let busy = true;
    const shown: unknown[] = [];
    const r = new VolumeReadout({ deformed: () => rest, lattice: () => lattice, busy: () => busy }, (n) => shown.push(n), 100, 10);
    r.setMesh(mesh);
    vi.advanceTimersByTime(1000);
    expect(shown).toHaveLength(0);
    busy = false;
    vi.advanceTimersByTime(150);
    expect(shown).toHaveLength(1);
    r.dispose();
  });

  it('waits for the edit to end when reading the shape would evaluate it (GPU backend), live otherwise', () => {
    const mesh = sphereMesh(8, 4);
    const rest = mesh.rest;
    const lattice = fitLattice(rest, { counts: [2, 2, 2] });
    let busy = true;
    let atHand = false;
    let reads = 0;
    const shown: unknown[] = [];
    const deformed = () => { reads++; return rest; };
    // a small model (under the live limit of 1000 vertices)
    const r = new VolumeReadout({ deformed, lattice: () => lattice, busy: () => busy, deformedAtHand: () => atHand }, (n) => shown.push(n), 100, 1000);
    r.setMesh(mesh);
    vi.advanceTimersByTime(1000);
    expect(shown).toHaveLength(0);
    expect(reads).toBe(0); // the shape was never asked for mid-edit
    atHand = true; // the CPU backend: the live shape costs nothing to read
    vi.advanceTimersByTime(150);
    expect(shown).toHaveLength(1);
    r.changed();
    atHand = false;
    vi.advanceTimersByTime(500);
    expect(shown).toHaveLength(1);
    busy = false;
    vi.advanceTimersByTime(150);
    expect(shown).toHaveLength(2);
    r.dispose();
  });
});

describe('VolumeReadout on a scene of several objects', () => {
  /** Two meshes' triangles as one model (the second's vertex numbers after the first's), one object each. */
  function scene(a: THREE.BufferGeometry, b: THREE.BufferGeometry): ModelTriangles {
    const pa = a.getAttribute('position').array as Float32Array, pb = b.getAttribute('position').array as Float32Array;
    const rest = new Float32Array(pa.length + pb.length);
    rest.set(pa); rest.set(pb, pa.length);
    const ia = a.index!.array, ib = b.index!.array;
    const index = new Uint32Array(ia.length + ib.length);
    index.set(ia); index.set(Array.from(ib, (v) => v + pa.length / 3), ia.length);
    return { rest, index, vertexCount: rest.length / 3, weldedRest: snapToGrid(rest),
      objects: [{ id: 'o1', start: 0, end: ia.length, firstVertex: 0, endVertex: pa.length / 3 },
        { id: 'o2', start: ia.length, end: index.length, firstVertex: pa.length / 3, endVertex: rest.length / 3 }] };
  }
  const alone = (g: THREE.BufferGeometry) => {
    const rest = new Float32Array(g.getAttribute('position').array as Float32Array);
    return { rest, index: Uint32Array.from(g.index!.array), vertexCount: rest.length / 3, weldedRest: snapToGrid(rest) };
  };
  /** The volume one object alone reads (the single-object readout, the reference). */
  function readAlone(mesh: ModelTriangles, deformed: Float32Array, lattice: Lattice): VolumeNumbers {
    const r = new VolumeReadout({ deformed: () => deformed, lattice: () => lattice }, () => {}, 100);
    r.setMesh(mesh);
    const n = r.computeNow()!;
    r.dispose();
    return n;
  }

  it('reads each object\'s volume as that object alone reads it, and the scene\'s as their sum', () => {
    const small = new THREE.SphereGeometry(1, 24, 12), big = new THREE.SphereGeometry(2, 24, 12).translate(5, 0, 0);
    const mesh = scene(small, big);
    const lattice = fitLattice(mesh.rest, { counts: [2, 2, 2] });
    // stretch the big sphere only, along y: its volume doubles, the small one's stays
    const split = small.getAttribute('position').array.length;
    const deformed = mesh.rest.map((v, i) => (i >= split && i % 3 === 1 ? 2 * v : v));
    const shown: VolumeNumbers[] = [];
    const r = new VolumeReadout({ deformed: () => deformed, lattice: () => lattice }, (n) => shown.push(n), 100);
    r.setMesh(mesh);
    vi.advanceTimersByTime(150);
    const n = shown.at(-1)!;
    expect(n.objects!.map((o) => o.id)).toEqual(['o1', 'o2']);
    const a = readAlone(alone(small), deformed.slice(0, split), lattice), b = readAlone(alone(big), deformed.slice(split), lattice);
    expect(n.objects![0]).toEqual({ id: 'o1', closed: true, volume: a.volume, restVolume: a.restVolume });
    expect(n.objects![1]).toEqual({ id: 'o2', closed: true, volume: b.volume, restVolume: b.restVolume });
    expect(n.objects![1]!.volume / n.objects![1]!.restVolume).toBeCloseTo(2, 5);
    expect(n.volume).toBe(a.volume + b.volume);
    expect(n.restVolume).toBe(a.restVolume + b.restVolume);
    r.dispose();
  });

  it('reads a closed object\'s volume beside an open one (the scene as a whole encloses none)', () => {
    const open = new THREE.CylinderGeometry(1, 1, 2, 16, 1, true), sphere = new THREE.SphereGeometry(1, 24, 12).translate(4, 0, 0);
    const mesh = scene(open, sphere);
    const lattice = fitLattice(mesh.rest, { counts: [2, 2, 2] });
    const r = new VolumeReadout({ deformed: () => mesh.rest, lattice: () => lattice }, () => {}, 100);
    r.setMesh(mesh);
    const n = r.computeNow()!;
    expect(n.closed).toBe(false);
    expect(volumeText(n)).toBe('');
    expect(n.objects![0]!.closed).toBe(false);
    expect(n.objects![0]!.volume).toBeNaN();
    expect(n.objects![1]!.closed).toBe(true);
    expect(n.objects![1]!.volume).toBe(readAlone(alone(sphere), mesh.rest.slice(open.getAttribute('position').array.length), lattice).volume);
    r.dispose();
  });
});
