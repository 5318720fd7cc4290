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
    for (let v = first; v < first + n; v++) {
      const w = v * s, gx = G[4 * v], gy = G[4 * v + 1], gz = G[4 * v + 2];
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
