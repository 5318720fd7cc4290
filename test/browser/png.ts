import { inflateSync } from 'node:zlib';

export interface Image { width: number; height: number; /** RGBA, 4 bytes per pixel */ data: Uint8Array }

/** Decodes the 8-bit RGB/RGBA, non-interlaced PNGs that Chromium screenshots produce. */
export function decodePng(png: Uint8Array): Image {
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  let offset = 8;
  let width = 0, height = 0, colourType = 0;
  const idat: Uint8Array[] = [];
  while (offset < png.length) {
    const length = view.getUint32(offset);
    const type = String.fromCharCode(...png.subarray(offset + 4, offset + 8));
    const body = png.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = view.getUint32(offset + 8);
      height = view.getUint32(offset + 12);
      const bitDepth = body[8];
      colourType = body[9];
      if (bitDepth !== 8 || (colourType !== 2 && colourType !== 6) || body[12] !== 0) {
        throw new Error(`unsupported PNG (bit depth ${bitDepth}, colour type ${colourType}, interlace ${body[12]})`);
      }
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    offset += 12 + length;
  }
  const channels = colourType === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = rows.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? rows.subarray((y - 1) * stride, y * stride) : new Uint8Array(stride);
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? row[x - channels] : 0;
      const b = up[x];
      const c = x >= channels ? up[x - channels] : 0;
      let predictor = 0;
      if (filter === 1) predictor = a;
      else if (filter === 2) predictor = b;
      else if (filter === 3) predictor = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      row[x] = (src[x] + predictor) & 0xff;
    }
  }
  const data = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    data[i * 4] = rows[i * channels];
    data[i * 4 + 1] = rows[i * channels + 1];
    data[i * 4 + 2] = rows[i * channels + 2];
    data[i * 4 + 3] = channels === 4 ? rows[i * channels + 3] : 255;
  }
  return { width, height, data };
}

export interface Region { x: number; y: number; width: number; height: number }

export interface PixelStats {
  /** The most common colour, taken as the background. */
  background: [number, number, number];
  /** Pixels differing from the background by more than a small threshold. */
  foreground: number;
  fraction: number;
  /** Distinct colours (4 bits per channel) among the foreground: shading gives many, flat fill few. */
  shades: number;
}

/** Counts pixels that are not background inside `region` (default: the whole image). */
export function pixelStats(image: Image, region: Region = { x: 0, y: 0, width: image.width, height: image.height }): PixelStats {
  const x0 = Math.max(0, Math.floor(region.x)), y0 = Math.max(0, Math.floor(region.y));
  const x1 = Math.min(image.width, Math.ceil(region.x + region.width)), y1 = Math.min(image.height, Math.ceil(region.y + region.height));
  const histogram = new Map<number, number>();
  const at = (x: number, y: number) => (y * image.width + x) * 4;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    const i = at(x, y);
    const key = (image.data[i] << 16) | (image.data[i + 1] << 8) | image.data[i + 2];
    histogram.set(key, (histogram.get(key) ?? 0) + 1);
  }
  let backgroundKey = 0, best = -1;
  for (const [key, n] of histogram) if (n > best) { best = n; backgroundKey = key; }
  const background: [number, number, number] = [backgroundKey >> 16, (backgroundKey >> 8) & 0xff, backgroundKey & 0xff];
  let foreground = 0;
  const shades = new Set<number>();
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) {
    const i = at(x, y);
    const d = Math.abs(image.data[i] - background[0]) + Math.abs(image.data[i + 1] - background[1]) + Math.abs(image.data[i + 2] - background[2]);
    if (d > 24) {
      foreground++;
      shades.add(((image.data[i] >> 4) << 8) | ((image.data[i + 1] >> 4) << 4) | (image.data[i + 2] >> 4));
    }
  }
  const total = Math.max(1, (x1 - x0) * (y1 - y0));
  return { background, foreground, fraction: foreground / total, shades: shades.size };
}
