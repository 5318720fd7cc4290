import { execFile } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';

const bin = fileURLToPath(new URL('../../bin/ffd.js', import.meta.url));
const built = existsSync(fileURLToPath(new URL('../../dist/cli/main.js', import.meta.url)));

describe('bin/ffd.js', () => {
  // `npm test` builds dist/ first; a bare `vitest run` before any build has nothing to spawn.
  const title = built ? 'runs the built CLI as a real process' : 'runs the built CLI (SKIPPED: dist/ is absent; run npm run build:lib)';
  it.skipIf(!built)(title, async () => {
    const { stdout, stderr } = await promisify(execFile)(process.execPath, [bin, '--help']);
    expect(stdout).toMatch(/Usage: ffd \[options\] \[command\]/);
    expect(stdout).toMatch(/deform .*\n.*fit .*\n.*resample/s);
    expect(stderr).toBe('');
  });
});
