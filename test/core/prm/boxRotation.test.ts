import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../../src/core/index.js';
import { anglesFromRotation, rotationFromAngles } from '../../../src/core/prm/boxRotation.js';
import { rng as random } from '../helpers.js';
import { pygemRotation } from './pygemReference.js';

const maxEntryDiff = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));
const rnd = random(42);
const randomAngle = (range: number) => (rnd() * 2 - 1) * range;

describe('rotationFromAngles', () => {
  it('is PyGeM\'s angles2matrix: Rx·Ry·Rz of counter-clockwise rotations, angles in degrees', () => {
    for (let t = 0; t < 200; t++) {
      const angles: Vec3 = [randomAngle(360), randomAngle(360), randomAngle(360)];
      expect(maxEntryDiff(rotationFromAngles(angles), pygemRotation(angles).flat())).toBeLessThan(1e-15);
    }
    // 90° about z takes x to y
    const r = rotationFromAngles([0, 0, 90]);
    expect([r[0], r[3], r[6]].map((v) => Math.round(v * 1e12) / 1e12)).toEqual([0, 1, 0]);
  });
});

describe('anglesFromRotation', () => {
  it('gives back the angles of a rotation with y in (−90°, 90°) and x, z in (−180°, 180°)', () => {
    for (let t = 0; t < 200; t++) {
      const angles: Vec3 = [randomAngle(179), randomAngle(89), randomAngle(179)];
      const back = anglesFromRotation(rotationFromAngles(angles));
      expect(maxEntryDiff(back, angles)).toBeLessThan(1e-11);
    }
  });

  it('rebuilds the matrix near and at gimbal lock (y = ±90°), where x and z are not separately determined', () => {
    for (const y of [90, -90, 89.9999999, -89.9999999, 90 - 1e-12, -90 + 1e-12, 89.99, 270, -270]) {
      for (let t = 0; t < 50; t++) {
        const r = rotationFromAngles([randomAngle(180), y, randomAngle(180)]);
        const back = anglesFromRotation(r);
        expect(back[1]).toBeGreaterThanOrEqual(-90);
        expect(back[1]).toBeLessThanOrEqual(90);
        expect(maxEntryDiff(rotationFromAngles(back), r)).toBeLessThan(1e-15);
      }
    }
  });

  it('rebuilds any rotation, angles past 180° included', () => {
    for (let t = 0; t < 500; t++) {
      const r = rotationFromAngles([randomAngle(720), randomAngle(720), randomAngle(720)]);
      expect(maxEntryDiff(rotationFromAngles(anglesFromRotation(r)), r)).toBeLessThan(1e-15);
    }
  });

  it('writes zero angles as 0, not −0', () => {
    expect(anglesFromRotation(rotationFromAngles([0, 0, 0])).map((a) => Object.is(a, 0))).toEqual([true, true, true]);
  });
});
