// The project's Vite dev server on a free port of the loopback, for the tests and benchmarks:
// the same modules (and ?raw shader files) the viewer loads, with the benchmark and test pages
// served (`testPages`), which `npm start` does not serve (testPages: false is the server as
// `npm start` runs it).
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** @returns {Promise<{ origin: string, port: number, close: () => Promise<void> }>} */
export async function startVite({ testPages = true } = {}) {
  const server = await createServer({
    root,
    logLevel: 'silent',
    server: { port: 0, host: '127.0.0.1', hmr: false },
    canyon: { testPages },
  });
  await server.listen();
  const { port } = server.httpServer.address();
  return { origin: `http://127.0.0.1:${port}`, port, close: () => server.close() };
}
