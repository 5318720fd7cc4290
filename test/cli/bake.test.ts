import { NodeIO } from '@gltf-transform/core';
import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { link, readdir, readFile, symlink, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';
import { createAnimation, fitLattice, poseAt, stringifyAnimation, stringifyLattice, type LatticeAnimation } from '../../src/core/index.js';
import { parseObj, readGltfPositions } from '../../src/io/index.js';
import { float32AtOrBelow } from '../../src/io/morphAnimation.js';
import { randomMotion, sphereDocument, validateGlb } from '../io/morphFixtures.js';
import { runCli, withTempDir } from './cliHarness.js';

const bin = fileURLToPath(new URL('../../bin/ffd.js', import.meta.url));
const built = existsSync(fileURLToPath(new URL('../../dist/cli/main.js', import.meta.url)));

const OBJ = ['o tet', 'v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 0.25 0.25 1', 'vn 0 0 -1', 'vn 0.57735 0.57735 0.57735',
  'f 1//1 3//1 2//1', 'f 2//2 3//2 4//2', ''].join('\n');

function tetAnimation(): LatticeAnimation {
  const rest = parseObj(OBJ).positions;
  const lattice = fitLattice(rest, { counts: [3, 3, 3], padding: 0.05 });
  const bent = lattice.clone();
  const q = lattice.index(1, 1, 2), p = bent.getPoint(q);
  bent.setPoint(q, [p[0] + 0.3, p[1] - 0.2, p[2] + 0.5]);
  return createAnimation({ lattice, interpolation: 'smooth', fps: 24, keys: [
    { time: 0, points: lattice.points }, { time: 0.5, points: bent.points }, { time: 1.5, points: lattice.points },
  ] });
}

describe('ffd bake', () => {
  it('glTF in → GLB with one morph target per key and a weights animation; Khronos-valid', () => withTempDir(async (dir) => {
    const doc = sphereDocument();
    const animation = randomMotion(readGltfPositions(doc), 3, 'smooth', 4);
    await writeFile(join(dir, 'ball.glb'), await new NodeIO().writeBinary(doc));
    await writeFile(join(dir, 'A.json'), stringifyAnimation(animation));
    const run = await runCli(['bake', '--animation', join(dir, 'A.json'), join(dir, 'ball.glb'), '--out', join(dir, 'out.glb')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    const bytes = await readFile(join(dir, 'out.glb'));
    expect((await validateGlb(bytes)).numErrors).toBe(0);
    const out = await new NodeIO().readBinary(bytes);
    const mesh = out.getRoot().listMeshes()[0];
    expect(mesh.listPrimitives()[0].listTargets()).toHaveLength(3);
    expect(mesh.getExtras().targetNames).toEqual(['pose0', 'pose1', 'pose2']);
    const sampler = out.getRoot().listAnimations()[0].listSamplers()[0];
    expect(sampler.getInterpolation()).toBe('CUBICSPLINE');
    expect(Array.from(sampler.getInput()!.getArray()!)).toEqual(animation.keys.map((k) => float32AtOrBelow(k.time)));
    // the base mesh is still the rest pose
    expect(out.getRoot().listAccessors()[0].getArray()).toEqual(doc.getRoot().listAccessors()[0].getArray());
  }));

  it('--frames N writes N files in the input format, frame f equal to `ffd deform` with poseAt(t_f)', () => withTempDir(async (dir) => {
    const animation = tetAnimation();
    await writeFile(join(dir, 'tet.obj'), OBJ);
    await writeFile(join(dir, 'A.json'), stringifyAnimation(animation));
    const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'tet.obj'), '--frames', '5', '-o', join(dir, 'frame_%04d.obj')]);
    expect(run).toEqual({ code: 0, stdout: '', stderr: '' });
    expect((await readdir(dir)).filter((f) => f.startsWith('frame_'))).toEqual(['frame_0000.obj', 'frame_0001.obj', 'frame_0002.obj', 'frame_0003.obj', 'frame_0004.obj']);
    for (let f = 0; f < 5; f++) {
      const t = (f / 4) * 1.5;
      await writeFile(join(dir, 'L.json'), stringifyLattice(poseAt(animation, t)));
      expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'tet.obj'), '-o', join(dir, 'deformed.obj')])).code).toBe(0);
      expect(await readFile(join(dir, `frame_000${f}.obj`), 'latin1')).toBe(await readFile(join(dir, 'deformed.obj'), 'latin1'));
    }
    // frame 1 (t = 0.375) really moved; the first and last frames are the rest pose
    expect(await readFile(join(dir, 'frame_0001.obj'), 'latin1')).not.toBe(await readFile(join(dir, 'frame_0000.obj'), 'latin1'));
    expect(parseObj(await readFile(join(dir, 'frame_0004.obj'), 'latin1')).positions).toEqual(parseObj(OBJ).positions);
  }));

  it.each([
    [['--frames', '3', '-o', 'x.obj'], 2, /--out \S*x\.obj: with --frames, --out needs exactly one frame-number field/],
    [['--frames', '3', '-o', 'x_%d_%d.obj'], 2, /exactly one frame-number field/],
    [['--frames', '3', '-o', 'x_%d.stl'], 2, /cannot write a \.obj input as \.stl/],
    [['--frames', '0', '-o', 'x_%d.obj'], 2, /option '-f, --frames <n>' argument '0' is invalid/],
    [['-o', 'x.glb'], 2, /morph targets need glTF or GLB input; use --frames N/],
  ])('usage errors exit 2 with one line: %j', (extra, code, message) => withTempDir(async (dir) => {
    await writeFile(join(dir, 'tet.obj'), OBJ);
    await writeFile(join(dir, 'A.json'), stringifyAnimation(tetAnimation()));
    const args = extra.map((a) => (a.startsWith('x') ? join(dir, a) : a));
    const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'tet.obj'), ...args]);
    expect(run.code).toBe(code);
    expect(run.stderr).toMatch(message);
    expect(run.stderr.trim().split('\n')).toHaveLength(1);
  }));

  it('a bad animation file exits 1 naming the file and the field', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'tet.obj'), OBJ);
    const json = JSON.parse(stringifyAnimation(tetAnimation()));
    json.keys[1].time = 2;
    await writeFile(join(dir, 'A.json'), JSON.stringify(json));
    const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'tet.obj'), '--frames', '2', '-o', join(dir, 'f%d.obj')]);
    expect(run.code).toBe(1);
    expect(run.stderr).toBe(`ffd: ${join(dir, 'A.json')}: keys[2].time: keys must be in strictly increasing time (1.5 follows 2)\n`);
  }));

  it('--frames refuses a pattern that names the input (directly, through a link or a hard link): nothing written', () => withTempDir(async (dir) => {
    const animation = stringifyAnimation(tetAnimation());
    await writeFile(join(dir, 'A.json'), animation);
    await writeFile(join(dir, 'frame_0000.obj'), OBJ);
    const direct = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'frame_0000.obj'), '--frames', '3', '-o', join(dir, 'frame_%04d.obj')]);
    expect(direct).toEqual({ code: 2, stdout: '', stderr: `ffd: --out ${join(dir, 'frame_%04d.obj')}: frame 0 (${join(dir, 'frame_0000.obj')}) is ${join(dir, 'frame_0000.obj')}, which this command reads; write the frames elsewhere\n` });
    await symlink(join(dir, 'frame_0000.obj'), join(dir, 'g_2.obj'));
    await link(join(dir, 'frame_0000.obj'), join(dir, 'h_1.obj'));
    for (const [pattern, frame] of [['g_%d.obj', 2], ['h_%d.obj', 1]] as const) {
      const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'frame_0000.obj'), '--frames', '3', '-o', join(dir, pattern)]);
      expect(run.code).toBe(2);
      expect(run.stderr).toMatch(new RegExp(`: frame ${frame} \\(.*\\) is .*frame_0000\\.obj, which this command reads`));
    }
    expect(await readFile(join(dir, 'frame_0000.obj'), 'latin1')).toBe(OBJ);
    expect((await readdir(dir)).sort()).toEqual(['A.json', 'frame_0000.obj', 'g_2.obj', 'h_1.obj']);
  }));

  it('--frames on glTF reads the input once: every frame is `ffd deform` of the input, also one back at rest after one that moved', () => withTempDir(async (dir) => {
    const doc = sphereDocument(6, 8);
    const motion = randomMotion(readGltfPositions(doc), 3, 'linear', 2);
    const rest = motion.shape.points;
    const animation = createAnimation({ lattice: motion.shape, interpolation: 'linear', keys: [
      { time: 0, points: rest }, { time: 1, points: motion.keys[1].points }, { time: 2, points: rest },
    ] });
    await writeFile(join(dir, 'ball.glb'), await new NodeIO().writeBinary(doc));
    await writeFile(join(dir, 'A.json'), stringifyAnimation(animation));
    expect(await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'ball.glb'), '--frames', '5', '-o', join(dir, 'f%d.glb')])).toEqual({ code: 0, stdout: '', stderr: '' });
    for (let f = 0; f < 5; f++) {
      await writeFile(join(dir, 'L.json'), stringifyLattice(poseAt(animation, f / 2)));
      expect((await runCli(['deform', '-l', join(dir, 'L.json'), join(dir, 'ball.glb'), '-o', join(dir, 'deformed.glb')])).code).toBe(0);
      expect(Buffer.compare(await readFile(join(dir, `f${f}.glb`)), await readFile(join(dir, 'deformed.glb')))).toBe(0);
    }
    expect(Buffer.compare(await readFile(join(dir, 'f4.glb')), await readFile(join(dir, 'f0.glb')))).toBe(0);
  }));

  it('--frames bounds the frame-number field width up front (one short line, nothing read or written)', () => withTempDir(async (dir) => {
    await writeFile(join(dir, 'tet.obj'), OBJ);
    const run = await runCli(['bake', '-a', join(dir, 'missing.json'), join(dir, 'tet.obj'), '--frames', '3', '-o', join(dir, 'frame_%99999d.obj')]);
    expect(run).toEqual({ code: 2, stdout: '', stderr: `ffd: --out ${join(dir, 'frame_%99999d.obj')}: the frame-number field's width is 99999; at most 16\n` });
    expect(await readdir(dir)).toEqual(['tet.obj']);
    expect((await runCli(['bake', '-a', join(dir, 'missing.json'), join(dir, 'tet.obj'), '--frames', '3', '-o', join(dir, 'f%016d.obj')])).stderr).toMatch(/missing\.json: cannot read/);
  }));

  it.each([
    ['key times float32 cannot tell apart', [0, 1, 1.0000000001], /A\.json: keys\[1\]\.time 1 and keys\[2\]\.time 1\.0000000001 are the same glTF time \(float32 1\): move them further apart\n$/],
    ['more keys than a morph bake takes', Array.from({ length: 1025 }, (_, i) => i), /A\.json: keys: 1025 keys; a morph-target bake takes at most 1024 \(one morph target per key\); use fewer keys, or ffd bake --frames\n$/],
  ])('morph bake: %s is exit 1 naming the animation file, nothing written', (_, times, message) => withTempDir(async (dir) => {
    const doc = sphereDocument(4, 6);
    const motion = randomMotion(readGltfPositions(doc), 1, 'linear');
    const animation = createAnimation({ lattice: motion.shape, keys: times.map((time) => ({ time, points: motion.keys[0].points })) });
    await writeFile(join(dir, 'ball.glb'), await new NodeIO().writeBinary(doc));
    await writeFile(join(dir, 'A.json'), stringifyAnimation(animation));
    const run = await runCli(['bake', '-a', join(dir, 'A.json'), join(dir, 'ball.glb'), '-o', join(dir, 'out.glb')]);
    expect(run.code).toBe(1);
    expect(run.stderr).toMatch(message);
    expect(run.stderr.split('\n')).toHaveLength(2);
    expect((await readdir(dir)).sort()).toEqual(['A.json', 'ball.glb']);
  }));

  const title = built ? 'runs as a real process through bin/ffd.js' : 'runs as a real process (SKIPPED: dist/ is absent; run npm run build:lib)';
  it.skipIf(!built)(title, () => withTempDir(async (dir) => {
    const doc = sphereDocument(6, 8);
    await writeFile(join(dir, 'ball.glb'), await new NodeIO().writeBinary(doc));
    await writeFile(join(dir, 'A.json'), stringifyAnimation(randomMotion(readGltfPositions(doc), 2, 'linear')));
    const { stdout, stderr } = await promisify(execFile)(process.execPath, [bin, 'bake', '-a', join(dir, 'A.json'), join(dir, 'ball.glb'), '-o', join(dir, 'out.glb')]);
    expect(stdout + stderr).toBe('');
    expect((await validateGlb(await readFile(join(dir, 'out.glb')))).numErrors).toBe(0);
    const help = await promisify(execFile)(process.execPath, [bin, '--help']);
    expect(help.stdout).toMatch(/bake \[options\] <input>/);
  }));
});
