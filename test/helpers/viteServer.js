// The project's Vite dev server for browser tests, with the test pages served.
export { startVite } from '../../tools/support/viteServer.js';
