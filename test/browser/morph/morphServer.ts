// A tiny server for the morph playback page: the page itself, three.js from node_modules, and GLBs
// held in memory. Only those three roots are served.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import type { AddressInfo } from 'node:net';
import { dirname, extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = dirname(fileURLToPath(import.meta.url));
const ROOTS: Record<string, string> = {
  '/morph/': HERE,
  '/three/': resolve(HERE, '../../../node_modules/three'),
};
const MIME: Record<string, string> = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.glb': 'model/gltf-binary' };

export interface MorphServer {
  url: string;
  /** Serves `bytes` at /model/<name> and returns its URL. */
  put(name: string, bytes: Uint8Array): string;
  close(): Promise<void>;
}

export async function serveMorphPage(): Promise<MorphServer> {
  const models = new Map<string, Uint8Array>();
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    const send = (body: Uint8Array | string, type: string) => {
      response.writeHead(200, { 'content-type': type, 'cache-control': 'no-store' });
      response.end(body);
    };
    if (path === '/') return send(await readFile(join(HERE, 'index.html')), MIME['.html']);
    if (path.startsWith('/model/') && models.has(path.slice(7))) return send(models.get(path.slice(7))!, MIME['.glb']);
    const root = Object.keys(ROOTS).find((prefix) => path.startsWith(prefix));
    if (root) {
      const base = ROOTS[root], file = normalize(join(base, path.slice(root.length)));
      if (file.startsWith(base + sep)) {
        try { return send(await readFile(file), MIME[extname(file)] ?? 'application/octet-stream'); } catch { /* 404 below */ }
      }
    }
    response.writeHead(404).end('not found');
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/`;
  return {
    url,
    put: (name, bytes) => { models.set(name, bytes); return `${url}model/${name}`; },
    close: () => new Promise<void>((ok) => { server.closeAllConnections(); server.close(() => ok()); }),
  };
}
