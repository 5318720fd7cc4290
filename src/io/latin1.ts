// Byte <-> string without a character encoding: each byte becomes one UTF-16 code unit 0..255 and
// back. Text formats are parsed this way so that any bytes outside the numbers (UTF-8 comments,
// odd encodings) survive a round trip unchanged. (TextDecoder('latin1') is windows-1252, which
// does not round-trip bytes 0x80..0x9f, hence the hand-written loop.)

const CHUNK = 0x8000;

export function bytesToLatin1(bytes: Uint8Array): string {
  const parts: string[] = [];
  for (let i = 0; i < bytes.length; i += CHUNK) {
    parts.push(String.fromCharCode.apply(null, bytes.subarray(i, i + CHUNK) as unknown as number[]));
  }
  return parts.join('');
}

/** Inverse of bytesToLatin1; code units above 255 (not produced by it) are truncated to a byte. */
export function latin1ToBytes(text: string): Uint8Array {
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}
