import * as THREE from 'three';

/**
 * Projects world points (flat xyz) to CSS pixel coordinates of a viewport of `width` x `height`
 * (origin top-left). Writes 3 numbers per point into `out`: x, y and 1 when the point is in front of the
 * camera and inside the depth range, else 0. Returns `out`.
 */
export function projectPoints(
  points: ArrayLike<number>, camera: THREE.Camera, width: number, height: number, out?: Float32Array,
): Float32Array {
  const n = Math.floor(points.length / 3);
  const res = out && out.length >= 3 * n ? out : new Float32Array(3 * n);
  camera.updateMatrixWorld();
  const m = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).elements;
  for (let i = 0; i < n; i++) {
    const x = points[3 * i]!, y = points[3 * i + 1]!, z = points[3 * i + 2]!;
    const cx = m[0]! * x + m[4]! * y + m[8]! * z + m[12]!;
    const cy = m[1]! * x + m[5]! * y + m[9]! * z + m[13]!;
    const cz = m[2]! * x + m[6]! * y + m[10]! * z + m[14]!;
    const cw = m[3]! * x + m[7]! * y + m[11]! * z + m[15]!;
    const visible = cw > 0 && cz >= -cw && cz <= cw;
    const inv = cw !== 0 ? 1 / cw : 0;
    res[3 * i] = (cx * inv * 0.5 + 0.5) * width;
    res[3 * i + 1] = (1 - (cy * inv * 0.5 + 0.5)) * height;
    res[3 * i + 2] = visible ? 1 : 0;
  }
  return res;
}
