// Reads a whole file into one byte array in chunks: fs.readFile stops at 2 GiB, a Uint8Array
// holds up to 4 GiB (buffer.constants.MAX_LENGTH), and an OBJ or PLY of 3 GiB is a valid input.
import { constants } from 'node:buffer';
import { open, readFile } from 'node:fs/promises';

const CHUNK = 1 << 28; // 256 MiB per read call

/** The file's bytes; throws a RangeError-free, coded error for files over the array limit. */
export async function readWholeFile(path: string): Promise<Uint8Array> {
  const handle = await open(path, 'r');
  try {
    const info = await handle.stat();
    // pipes, character devices and the like report no size: let readFile stream them
    if (!info.isFile()) return await readFile(handle);
    if (info.size > constants.MAX_LENGTH) {
      throw Object.assign(new Error(`is ${info.size} bytes; the largest file ffd can hold in memory is ${constants.MAX_LENGTH} bytes`), { code: 'ETOOBIG' });
    }
    const bytes = Buffer.allocUnsafe(info.size);
    let at = 0;
    while (at < info.size) {
      const { bytesRead } = await handle.read(bytes, at, Math.min(CHUNK, info.size - at), at);
      if (bytesRead === 0) break; // the file shrank while we read it
      at += bytesRead;
    }
    return at === info.size ? bytes : bytes.subarray(0, at);
  } finally {
    await handle.close();
  }
}
