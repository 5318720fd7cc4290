import { defineConfig } from 'vite';

// The editor: index.html + src/app. `npm start` serves it; PORT picks the port.
const port = process.env.PORT ? Number(process.env.PORT) : 5173;
// Cross-origin isolation, so SharedArrayBuffer exists and workers can write results in place
// (latticework/web). The editor loads nothing cross-origin; without these headers it still works,
// copying chunks to its workers instead.
const headers = { 'Cross-Origin-Opener-Policy': 'same-origin', 'Cross-Origin-Embedder-Policy': 'require-corp' };

export default defineConfig({
  root: '.',
  build: { outDir: 'dist-app', emptyOutDir: true, sourcemap: true, chunkSizeWarningLimit: 2000 },
  server: { host: '127.0.0.1', port, strictPort: Boolean(process.env.PORT), headers },
  preview: { host: '127.0.0.1', port, strictPort: Boolean(process.env.PORT), headers },
});
