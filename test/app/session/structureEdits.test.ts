import { describe, expect, it } from 'vitest';
import { fitLattice, Lattice, parsePrm, stringifyLattice, stringifyPrm } from '../../../src/core/index.js';
import { renderPrm } from '../../core/prm/prmStyles.js';
import { PYGEM_CASES } from '../../core/prm/prmCases.js';
import { StructureEdits, type StructureHost } from '../../../src/app/session/structureEdits.js';
import { JobQueue } from '../../../src/app/jobs/jobQueue.js';
import { createEditorEvents } from '../../../src/app/events/editorEvents.js';

function setup() {
  const rest = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]);
  const jobs = new JobQueue();
  const log: string[] = [];
  const state = { lattice: fitLattice(rest, { counts: [4, 4, 4] }), fit: { oriented: false, padding: 0.05 }, failReplace: false };
  const host: StructureHost = {
    lattice: () => state.lattice,
    vertexCount: () => rest.length / 3,
    restPositions: () => rest,
    fit: () => state.fit,
    setFit: (f) => { state.fit = f; },
    replace: (l, label) => {
      if (state.failReplace) throw new Error('degenerate frame');
      state.lattice = l;
      log.push(`replace ${label}`);
    },
    run: (job) => jobs.run(job),
    working: async (_t, job) => job(),
    frame: () => log.push('frame'),
  };
  const events = createEditorEvents();
  events.on('status', (t) => log.push(`status ${t}`));
  events.on('error', (t) => log.push(`error ${t}`));
  events.on('changed', () => log.push('changed'));
  return { state, log, jobs, edits: new StructureEdits(host, events) };
}

describe('StructureEdits', () => {
  it('each edit is one replace named for what it did; no-op edits queue nothing', async () => {
    const { state, log, jobs, edits } = setup();
    edits.setCounts([4, 4, 4]);
    edits.setOutside('keep');
    edits.setCounts([5, 4, 3]);
    edits.setBasis(1, 'bspline');
    edits.setOutside('extend');
    await jobs.idle();
    expect(log).toEqual(['replace Resolution', 'replace Basis', 'replace Outside mode']);
    expect(state.lattice.counts).toEqual([5, 4, 3]);
    expect(state.lattice.basis).toEqual(['bernstein', 'bspline', 'bernstein']);
    expect(state.lattice.outside).toBe('extend');
  });

  it('re-fit keeps counts, bases and outside mode and takes the new fit settings', async () => {
    const { state, jobs, edits } = setup();
    edits.setCounts([3, 5, 4]);
    edits.refit({ padding: 0.2 });
    await jobs.idle();
    expect(state.fit).toEqual({ oriented: false, padding: 0.2 });
    expect(state.lattice.counts).toEqual([3, 5, 4]);
    const fresh = fitLattice(new Float32Array([0, 0, 0, 1, 1, 1]), { counts: [3, 5, 4], padding: 0.2 });
    expect(state.lattice.frame).toEqual(fresh.frame);
  });

  it('re-fit keeps a falloff outside mode with its distance and curve', async () => {
    const { state, log, jobs, edits } = setup();
    state.lattice = state.lattice.with({ outside: 'falloff', falloff: { distance: 0.4, curve: 'linear' } });
    edits.refit({ padding: 0.2 });
    await jobs.idle();
    expect(log.filter((l) => l.startsWith('error'))).toEqual([]);
    expect(state.lattice.outside).toBe('falloff');
    expect(state.lattice.falloff).toEqual({ distance: 0.4, curve: 'linear' });
  });

  it('the shape choice re-fits as a cylinder or sphere around the model (one step), keeps counts, at least 8 around; Re-fit keeps the shape', async () => {
    const { state, log, jobs, edits } = setup();
    const rest = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]);
    edits.setCounts([3, 4, 5]);
    edits.setBasis('all', 'bspline');
    await jobs.idle();
    log.length = 0;
    await edits.setShape('cylinder');
    expect(log).toEqual(['replace Lattice shape']);
    expect(state.lattice.shape.kind).toBe('cylinder');
    expect(state.lattice.counts).toEqual([3, 8, 5]);
    // a solid cylinder's radial axis must pass through the axis ring: not a B-spline there
    expect(state.lattice.basis).toEqual(['bernstein', 'bspline', 'bspline']);
    const fresh = fitLattice(rest, { shape: 'cylinder', counts: [3, 8, 5], basis: ['bernstein', 'bspline', 'bspline'], padding: 0.05 });
    expect(state.lattice.frame).toEqual(fresh.frame);
    await edits.setShape('cylinder');
    expect(log).toEqual(['replace Lattice shape']); // no-op
    await edits.refit({ padding: 0.2 });
    expect(state.lattice.shape.kind).toBe('cylinder');
    expect(state.lattice.frame).toEqual(fitLattice(rest, { shape: 'cylinder', counts: [3, 8, 5], basis: ['bernstein', 'bspline', 'bspline'], padding: 0.2 }).frame);
    await edits.setShape('sphere');
    expect(state.lattice.shape.kind).toBe('sphere');
    expect(state.lattice.basis).toEqual(['bernstein', 'bspline', 'bernstein']);
    await edits.setShape('box');
    expect(state.lattice.shape.kind).toBe('box');
    expect(state.lattice.counts).toEqual([3, 8, 5]);
    expect(state.lattice.frame).toEqual(fitLattice(rest, { counts: [3, 8, 5], padding: 0.2 }).frame);
  });

  it('a lattice file over the editor limit, or broken, is refused naming the file; the lattice stays', async () => {
    const { state, log, jobs, edits } = setup();
    const before = state.lattice;
    const big = new Lattice({ counts: [17, 2, 2], frame: { origin: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] } });
    edits.loadText('big.json', stringifyLattice(big));
    edits.loadText('broken.json', '{ nope');
    await jobs.idle();
    expect(state.lattice).toBe(before);
    expect(log[0]).toMatch(/^error big\.json: counts\[0\] is 17; the editor edits up to 16/);
    expect(log[1]).toMatch(/^error broken\.json/);
    edits.loadText('ok.json', stringifyLattice(new Lattice({ counts: [3, 3, 3], frame: before.frame })));
    await jobs.idle();
    expect(log.slice(2)).toEqual(['replace Load lattice', 'frame', 'status Loaded lattice from ok.json']);
  });

  it('a .prm (by its name) is read as PyGeM\'s parameter file; a broken one is refused naming the file', async () => {
    const { state, log, jobs, edits } = setup();
    const text = renderPrm(PYGEM_CASES[1]!.params, 'pygem2');
    edits.loadText('wing.PRM', text);
    await jobs.idle();
    expect(log).toEqual(['replace Load lattice', 'frame', 'status Loaded lattice from wing.PRM']);
    expect(stringifyPrm(state.lattice)).toBe(stringifyPrm(parsePrm(text, 'wing.PRM')));
    expect(state.lattice.counts).toEqual(PYGEM_CASES[1]!.params.n);
    const before = state.lattice;
    edits.loadText('broken.prm', '[Box info]\nn control points x: 0\n');
    await jobs.idle();
    expect(state.lattice).toBe(before);
    expect(log.at(-1)).toMatch(/^error broken\.prm: /);
  });

  it('a failed rebind is reported with the edit name', async () => {
    const { state, log, jobs, edits } = setup();
    state.failReplace = true;
    edits.reset();
    await jobs.idle();
    expect(log).toEqual(['error Reset lattice failed: degenerate frame', 'changed']);
  });
});
