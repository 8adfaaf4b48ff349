// The project's Vite dev server on a free port, so browser tests load the same modules (and
// ?raw shader files) the app does.
import { createServer } from 'vite';
import { REPOSITORY } from './sharedData.js';

export async function startVite() {
  const server = await createServer({
    root: REPOSITORY,
    logLevel: 'silent',
    server: { port: 0, host: '127.0.0.1', hmr: false },
  });
  await server.listen();
  const address = server.httpServer.address();
  return { origin: `http://127.0.0.1:${address.port}`, close: () => server.close() };
}
