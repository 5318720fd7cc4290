#!/usr/bin/env node
// The ffd command: runs the compiled CLI in dist/ (built by `npm run build:lib`, or on npm ci).
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const mainUrl = new URL('../dist/cli/main.js', import.meta.url);
if (!existsSync(fileURLToPath(mainUrl))) {
  process.stderr.write('ffd: the compiled CLI (dist/cli/main.js) is missing; run `npm run build:lib` first\n');
  process.exit(1);
}
const { main } = await import(mainUrl.href);
process.exitCode = await main(process.argv.slice(2));
