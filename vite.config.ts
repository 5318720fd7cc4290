import { defineConfig } from 'vite';

// The editor: index.html + src/app. `npm start` serves it; PORT picks the port.
const port = process.env.PORT ? Number(process.env.PORT) : 5173;

export default defineConfig({
  root: '.',
  build: { outDir: 'dist-app', emptyOutDir: true, sourcemap: true, chunkSizeWarningLimit: 2000 },
  server: { host: '127.0.0.1', port, strictPort: Boolean(process.env.PORT) },
  preview: { host: '127.0.0.1', port, strictPort: Boolean(process.env.PORT) },
});
