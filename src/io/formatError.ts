/**
 * A mesh file that cannot be read: the message names the problem and where (line or byte offset),
 * never the file name, which the caller (the CLI) knows and prefixes.
 */
export class MeshFormatError extends Error {
  override readonly name = 'MeshFormatError';
}
