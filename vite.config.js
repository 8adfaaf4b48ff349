import { defineConfig } from 'vite';

// The viewer is a static site: index.html at the root, datasets under public/ (served and copied
// as they are), everything else bundled into dist/.
export default defineConfig({
  root: '.',
  publicDir: 'public',
  base: './',
  server: { port: 5173, strictPort: false },
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 2000 },
});
