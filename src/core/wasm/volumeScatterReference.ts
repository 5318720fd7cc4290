/** The plain-JS twin of the volume-gradient scatter (volumeKernels.wat): same layout, same rounding. */
import { checkRun, type VolumeScatter } from './volumeLayout.js';

export class ReferenceVolumeScatter implements VolumeScatter {
  weights = new Float64Array(0);
  grad = new Float64Array(0);
  acc = new Float64Array(0);
  private vertices = 0; private perVertex = 0; private nodes = 0;

  reserve(vertices: number, perVertex: number, nodes: number): this {
    this.vertices = vertices; this.perVertex = perVertex; this.nodes = nodes;
    this.weights = new Float64Array(vertices * perVertex);
    this.grad = new Float64Array(4 * vertices);
    this.acc = new Float64Array(4 * nodes);
    return this;
  }

  scatterRun(first: number, n: number, mx: number, my: number, mz: number): void {
    checkRun(this.vertices, this.perVertex, this.nodes, first, n, mx, my, mz);
    const W = this.weights, G = this.grad, acc = this.acc, s = mx + my + mz;
    // in pairs, as the kernel: acc += wc₁·g₁ + wc₂·g₂; the odd last vertex alone
    const end = first + n;
    for (let v = first; v + 1 < end; v += 2) {
      const w1 = v * s, w2 = w1 + s, g1 = 4 * v, g2 = g1 + 4;
      const x1 = G[g1], y1 = G[g1 + 1], z1 = G[g1 + 2], x2 = G[g2], y2 = G[g2 + 1], z2 = G[g2 + 2];
      let q = 0;
      for (let a = 0; a < mx; a++) {
        const wa1 = W[w1 + a], wa2 = W[w2 + a];
        for (let b = 0; b < my; b++) {
          const wab1 = wa1 * W[w1 + mx + b], wab2 = wa2 * W[w2 + mx + b];
          for (let c = 0; c < mz; c++, q += 4) {
            const wc1 = wab1 * W[w1 + mx + my + c], wc2 = wab2 * W[w2 + mx + my + c];
            acc[q] += wc1 * x1 + wc2 * x2; acc[q + 1] += wc1 * y1 + wc2 * y2; acc[q + 2] += wc1 * z1 + wc2 * z2;
          }
        }
      }
    }
    if (n % 2 === 1) {
      const v = end - 1, w = v * s, gx = G[4 * v], gy = G[4 * v + 1], gz = G[4 * v + 2];
      let q = 0;
      for (let a = 0; a < mx; a++) {
        const wa = W[w + a];
        for (let b = 0; b < my; b++) {
          const wab = wa * W[w + mx + b];
          for (let c = 0; c < mz; c++, q += 4) {
            const wc = wab * W[w + mx + my + c];
            acc[q] += wc * gx; acc[q + 1] += wc * gy; acc[q + 2] += wc * gz;
          }
        }
      }
    }
  }

  dispose(): void {
    this.weights = this.grad = this.acc = new Float64Array(0);
    this.vertices = this.perVertex = this.nodes = 0;
  }
}
