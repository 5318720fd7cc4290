// The weights sidecar: one number per vertex, one a line, in the mesh's vertex order (for OBJ: one
// per `v` line, the format having no slot for them). Blank lines and `#` comments are skipped.
import { FfdError } from '../core/errors.js';

/** Parses a sidecar for `count` vertices; errors name the line and what is wrong. */
export function parseWeightsText(text: string, count: number): Float64Array {
  const out = new Float64Array(count);
  let n = 0;
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i].replace(/#.*/, '').trim();
    if (line === '') continue;
    const w = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(line) ? Number(line) : NaN;
    if (Number.isNaN(w)) throw new FfdError(`line ${i + 1}: ${JSON.stringify(line.slice(0, 40))} is not a number`);
    if (!(w >= 0 && w <= 1)) throw new FfdError(`line ${i + 1}: weight ${line} is outside [0, 1]`);
    if (n === count) throw new FfdError(`more weights than the mesh's ${count} vertices (line ${i + 1})`);
    out[n++] = w;
  }
  if (n !== count) throw new FfdError(`${n} weights for the mesh's ${count} vertices (one per vertex is needed)`);
  return out;
}

/** The sidecar of `weights`: one shortest round-trip number a line. */
export function stringifyWeightsText(weights: ArrayLike<number>): string {
  let text = '';
  for (let i = 0; i < weights.length; i++) text += `${weights[i]}\n`;
  return text;
}
