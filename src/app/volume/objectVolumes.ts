import { meshVolume, signedVolume } from '../../core/index.js';
import type { ObjectVolumeNumbers } from './volumeReadout.js';

/** One object's closedness (decided once per model) and its volume at rest (NaN when open). */
export interface ObjectVolume { closed: boolean; restVolume: number }

/** Whether the triangles `index` enclose a volume (on the welded copy), and that volume at rest (NaN if not). */
export function restVolumeOf(welded: Float32Array, rest: Float32Array, index: Uint32Array): ObjectVolume {
  const closed = index.length > 0 && meshVolume(welded, index).closed;
  return { closed, restVolume: closed ? signedVolume(rest, index) : NaN };
}

/** An object's volume now, as the outliner shows it: "4.1888 (+0.56%)"; '' for an open one. */
export function objectVolumeText(n: { volume: number; restVolume: number; closed: boolean } | undefined): string {
  if (!n || !n.closed) return '';
  const pct = n.restVolume !== 0 ? ((n.volume - n.restVolume) / Math.abs(n.restVolume)) * 100 : 0;
  return `${n.volume.toPrecision(5)} (${pct >= 0 ? '+' : '−'}${Math.abs(pct).toFixed(2)}%)`;
}

/** Outliner rows with each object's volume text (several objects; the readout's last numbers). */
export function withVolumes<R extends { id: string }>(rows: R[], numbers: { objects?: readonly ObjectVolumeNumbers[] } | null): (R & { volume?: string })[] {
  const each = numbers?.objects;
  if (!each) return rows;
  return rows.map((r) => {
    const volume = objectVolumeText(each.find((o) => o.id === r.id));
    return volume ? { ...r, volume } : r;
  });
}
