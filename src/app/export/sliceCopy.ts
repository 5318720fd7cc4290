type TypedArray = Float32Array | Float64Array | Int8Array | Int16Array | Int32Array | Uint8Array | Uint16Array | Uint32Array | Uint8ClampedArray;

/** Elements copied per task: a few milliseconds of memcpy, far under a 50 ms long task. */
export const SLICE = 1 << 20;

/** Yields to the event loop (a message, not setTimeout: no 4 ms clamp after a few nested calls). */
function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => { channel.port1.close(); resolve(); };
    channel.port2.postMessage(null);
  });
}

/**
 * A copy of `array`, made `slice` elements per task so a big array (a 12 MB index) never holds the page
 * for one long task; the copy can then be transferred to a worker while the source stays.
 */
export async function copyInSlices<T extends TypedArray>(array: T, slice = SLICE): Promise<T> {
  const out = new (array.constructor as new (n: number) => T)(array.length);
  for (let from = 0; from < array.length; from += slice) {
    if (from > 0) await nextTask();
    out.set(array.subarray(from, Math.min(array.length, from + slice)) as ArrayLike<number> as never, from);
  }
  return out;
}
