// Empties dist/ before the library build, so a removed source file never ships as a stale .js.
import { rmSync } from 'node:fs';

rmSync(new URL('../dist', import.meta.url), { recursive: true, force: true });
