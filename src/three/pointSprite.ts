import * as THREE from 'three';

/** A small round alpha texture for THREE.Points (built from data, so it also works in node). */
export function createDiscTexture(size = 32): THREE.DataTexture {
  const data = new Uint8Array(size * size * 4);
  const r = size / 2;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const dx = x + 0.5 - r;
      const dy = y + 0.5 - r;
      const d = Math.sqrt(dx * dx + dy * dy);
      const a = Math.max(0, Math.min(1, r - d)) * 255;
      const o = 4 * (y * size + x);
      const edge = d > r - 2.5 ? 40 : 255; // dark rim so points read on white models
      data[o] = edge;
      data[o + 1] = edge;
      data[o + 2] = edge;
      data[o + 3] = a;
    }
  }
  const tex = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  tex.needsUpdate = true;
  tex.magFilter = THREE.LinearFilter;
  tex.minFilter = THREE.LinearFilter;
  return tex;
}
