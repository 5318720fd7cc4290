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
