// The two kinds of expected failure, each with its exit code; anything else is a bug.

/** Bad command line (exit 2): the message is printed after "ffd: ". */
export class UsageError extends Error {
  override readonly name = 'UsageError';
}

/** A file that cannot be read, parsed or written (exit 1): printed as "ffd: <file>: <problem>". */
export class InputError extends Error {
  override readonly name = 'InputError';
  constructor(readonly file: string, readonly problem: string) {
    super(`${file}: ${problem}`);
  }
}

const FS_PROBLEMS: Readonly<Record<string, string>> = {
  ENOENT: 'no such file or directory',
  EACCES: 'permission denied',
  EPERM: 'operation not permitted',
  EISDIR: 'is a directory',
  ENOTDIR: 'a parent is not a directory',
  ENOSPC: 'no space left on the device',
  EROFS: 'read-only file system',
  EEXIST: 'already exists',
  ENAMETOOLONG: 'the file name is too long',
  // raised by atomicWrite.ts with their own wording
  EDANGLING: '',
  ENOTFILE: '',
  EREADONLY: '',
};

/** A short reason for a Node fs error, without the path and syscall Node puts in its message. */
export function describeFsError(error: unknown): string | null {
  const code = (error as NodeJS.ErrnoException | null)?.code;
  if (typeof code !== 'string' || !code.startsWith('E')) return null;
  return FS_PROBLEMS[code] || `${(error as Error).message.replace(/^[A-Z]+: /, '').replace(/, \w+ '.*'$/, '')}`;
}
