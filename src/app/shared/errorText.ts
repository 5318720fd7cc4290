/** The message of a thrown value, for the status line. */
export function errorText(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
