// PLY scalar types: sizes, binary access and how a coordinate is stored back in each.
import { formatFloat32, formatFloat64 } from './numberText.js';

export type PlyScalarType = 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32' | 'float32' | 'float64';

/** Both spellings PLY files use (`uchar` / `uint8`...). */
const TYPE_NAMES: Record<string, PlyScalarType> = {
  char: 'int8', int8: 'int8', uchar: 'uint8', uint8: 'uint8',
  short: 'int16', int16: 'int16', ushort: 'uint16', uint16: 'uint16',
  int: 'int32', int32: 'int32', uint: 'uint32', uint32: 'uint32',
  float: 'float32', float32: 'float32', double: 'float64', float64: 'float64',
};

export function plyScalarType(name: string): PlyScalarType | undefined {
  return Object.prototype.hasOwnProperty.call(TYPE_NAMES, name) ? TYPE_NAMES[name] : undefined;
}

export const PLY_TYPE_SIZE: Readonly<Record<PlyScalarType, number>> = {
  int8: 1, uint8: 1, int16: 2, uint16: 2, int32: 4, uint32: 4, float32: 4, float64: 8,
};

const INTEGER_RANGE: Readonly<Record<string, readonly [number, number]>> = {
  int8: [-128, 127], uint8: [0, 255], int16: [-32768, 32767], uint16: [0, 65535],
  int32: [-2147483648, 2147483647], uint32: [0, 4294967295],
};

export function readPlyScalar(view: DataView, offset: number, type: PlyScalarType, little: boolean): number {
  switch (type) {
    case 'int8': return view.getInt8(offset);
    case 'uint8': return view.getUint8(offset);
    case 'int16': return view.getInt16(offset, little);
    case 'uint16': return view.getUint16(offset, little);
    case 'int32': return view.getInt32(offset, little);
    case 'uint32': return view.getUint32(offset, little);
    case 'float32': return view.getFloat32(offset, little);
    case 'float64': return view.getFloat64(offset, little);
  }
}

/** The value an integer property can hold nearest to x (rounded, clamped). */
function toInteger(x: number, type: PlyScalarType): number {
  const [lo, hi] = INTEGER_RANGE[type];
  return Math.min(hi, Math.max(lo, Math.round(x)));
}

export function writePlyScalar(view: DataView, offset: number, type: PlyScalarType, little: boolean, x: number): void {
  switch (type) {
    case 'int8': view.setInt8(offset, toInteger(x, type)); break;
    case 'uint8': view.setUint8(offset, toInteger(x, type)); break;
    case 'int16': view.setInt16(offset, toInteger(x, type), little); break;
    case 'uint16': view.setUint16(offset, toInteger(x, type), little); break;
    case 'int32': view.setInt32(offset, toInteger(x, type), little); break;
    case 'uint32': view.setUint32(offset, toInteger(x, type), little); break;
    case 'float32': view.setFloat32(offset, x, little); break;
    case 'float64': view.setFloat64(offset, x, little); break;
  }
}

/** ASCII spelling of x in a property of this type: float32 keeps float32 precision only. */
export function formatPlyScalar(x: number, type: PlyScalarType): string {
  if (type === 'float64') return formatFloat64(x);
  if (type === 'float32') return formatFloat32(x);
  return String(toInteger(x, type));
}
