import type * as THREE from 'three';
import { keyLattice, type LatticeAnimation } from '../../core/index.js';
import { LatticeHelper } from '../../three/LatticeHelper.js';

/** The keys just before and after time t (strictly), −1 where there is none. */
export function neighbourKeys(animation: LatticeAnimation, t: number): [number, number] {
  let prev = -1, next = -1;
  animation.keys.forEach((k, i) => {
    if (k.time < t - 1e-9) prev = i;
    else if (k.time > t + 1e-9 && next < 0) next = i;
  });
  return [prev, next];
}

/**
 * Onion skin: thin translucent copies of the lattice at the previous key (warm) and the next key (cool),
 * as Blender's onion skinning colours them. Lines only; drawn under the live lattice.
 */
export class OnionSkin {
  private readonly prev = new LatticeHelper({ line: 0xff7a66 });
  private readonly next = new LatticeHelper({ line: 0x66d988 });
  private shown = '';

  constructor(scene: THREE.Object3D) {
    for (const h of [this.prev, this.next]) {
      h.name = 'OnionSkin';
      h.ghostStyle(0.6);
      h.visible = false;
      scene.add(h);
    }
  }

  /** Shows the neighbours of t (or nothing when off / no animation); redraws only when they change. */
  update(animation: LatticeAnimation | null, t: number, on: boolean): boolean {
    const [p, n] = on && animation ? neighbourKeys(animation, t) : [-1, -1];
    const key = `${p}|${n}|${animation ? animation.keys.length : 0}`;
    // the same neighbours of another animation (an edited key) must redraw too
    if (key === this.shown && this.lastAnimation === animation) return false;
    this.shown = key;
    this.lastAnimation = animation;
    this.show(this.prev, animation, p);
    this.show(this.next, animation, n);
    return true;
  }

  /** The neighbour keys currently drawn (tests). */
  get visibleKeys(): number {
    return Number(this.prev.visible) + Number(this.next.visible);
  }

  dispose(): void {
    this.prev.removeFromParent();
    this.next.removeFromParent();
    this.prev.dispose();
    this.next.dispose();
  }

  private lastAnimation: LatticeAnimation | null = null;

  private show(helper: LatticeHelper, animation: LatticeAnimation | null, index: number): void {
    helper.visible = !!animation && index >= 0;
    if (animation && index >= 0) helper.update(keyLattice(animation, index));
  }
}
