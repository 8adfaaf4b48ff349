import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { CONTENT_SECURITY_POLICY, SECURITY_HEADERS } from './src/app/contentSecurityPolicy.js';

const vendor = {
  'vendor/x3dom.js': fileURLToPath(new URL('./node_modules/x3dom/x3dom.js', import.meta.url)),
  'vendor/x3dom.css': fileURLToPath(new URL('./node_modules/x3dom/x3dom.css', import.meta.url)),
};

/**
 * x3dom is a classic script that must define its globals before Canyon's module registers its
 * nodes: pages load it from vendor/, which this plugin serves in development and copies into
 * the build.
 */
function x3domVendor() {
  return {
    name: 'canyon-x3dom-vendor',
    configureServer(server) {
      // pages that embed Canyon as a user would (<script src="canyon.js">) get the library
      // build, made once per server start
      let library = null;
      for (const name of ['canyon.js', 'canyon.css']) {
        server.middlewares.use(`/${name}`, async (request, response) => {
          library ??= import('./tools/buildLibrary.js').then(async ({ buildLibrary }) => {
            const folder = fileURLToPath(
              new URL('./node_modules/.canyon-library/', import.meta.url),
            );
            await buildLibrary(folder);
            return folder;
          });
          const folder = await library;
          response.setHeader('content-type', name.endsWith('.js') ? 'text/javascript' : 'text/css');
          response.end(fs.readFileSync(`${folder}${name}`));
        });
      }
      for (const [name, file] of Object.entries(vendor)) {
        server.middlewares.use(`/${name}`, (request, response) => {
          response.setHeader('content-type', name.endsWith('.js') ? 'text/javascript' : 'text/css');
          response.end(fs.readFileSync(file));
        });
      }
    },
    generateBundle() {
      for (const [name, file] of Object.entries(vendor))
        this.emitFile({ type: 'asset', fileName: name, source: fs.readFileSync(file) });
    },
  };
}

/** Canyon's pages (not the test pages) carry its content security policy, served and built. */
const PAGES = new Set(['/index.html', '/slices.html', '/hybrid.html']);
function contentSecurityPolicy() {
  return {
    name: 'canyon-content-security-policy',
    transformIndexHtml: {
      order: 'pre',
      handler(html, context) {
        if (!PAGES.has(context.path)) return html;
        return [
          {
            tag: 'meta',
            attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
            injectTo: 'head-prepend',
          },
        ];
      },
    },
  };
}

/**
 * Every response of the dev and preview servers carries Canyon's security headers (the policy
 * with frame-ancestors, which a <meta> cannot carry), and the benchmark and test pages (tools/,
 * test/) are served only to a server started with `canyon: { testPages: true }` (the tests and
 * benches do): they open datasets for automation, not for a link someone sent.
 */
function securityHeaders() {
  let testPages = false;
  const guard = (request, response, next) => {
    for (const [name, value] of Object.entries(SECURITY_HEADERS)) response.setHeader(name, value);
    let pathname;
    try {
      pathname = path.posix.normalize(decodeURIComponent((request.url ?? '/').split('?')[0]));
    } catch {
      pathname = '/tools/';
    }
    if (!testPages && /^\/+(tools|test)(\/|$)/.test(pathname)) {
      response.statusCode = 404;
      response.setHeader('content-type', 'text/plain');
      response.end('Not served: benchmark and test pages are only served to the tests.\n');
      return;
    }
    next();
  };
  return {
    name: 'canyon-security-headers',
    config(config) {
      testPages = config.canyon?.testPages === true;
    },
    configureServer(server) {
      server.middlewares.use(guard);
    },
    configurePreviewServer(server) {
      server.middlewares.use(guard);
    },
  };
}

/**
 * A folder of public/ (or, previewed, of dist/) that holds an index.html is served at its own
 * address, as every static server serves a folder: `/figure2/` is public/figure2/index.html, and
 * `/figure2` is sent there (its page names its files relative to the folder). Vite serves
 * public/'s files by their exact names only, so the header's link to the paper's Figure 2 was a
 * 404 under `npm start`.
 */
function folderIndexes() {
  const middleware = (folder) => (request, response, next) => {
    const [pathname, query] = (request.url ?? '/').split(/\?(.*)/s);
    let name;
    try {
      name = path.posix.normalize(decodeURIComponent(pathname));
    } catch {
      return next();
    }
    if (name === '/' || name.includes('\0') || !name.startsWith('/')) return next();
    const index = path.join(folder, name, 'index.html');
    if (!index.startsWith(folder + path.sep) || !fs.existsSync(index)) return next();
    if (!name.endsWith('/')) {
      response.statusCode = 301;
      response.setHeader('location', `${name}/${query ? `?${query}` : ''}`);
      response.end();
      return;
    }
    request.url = `${name}index.html${query ? `?${query}` : ''}`;
    next();
  };
  let publicFolder;
  let outFolder;
  return {
    name: 'canyon-folder-indexes',
    configResolved(config) {
      publicFolder = config.publicDir;
      outFolder = path.resolve(config.root, config.build.outDir);
    },
    configureServer(server) {
      server.middlewares.use(middleware(publicFolder));
    },
    configurePreviewServer(server) {
      server.middlewares.use(middleware(outFolder));
    },
  };
}

// The viewer is a static site: the pages at the root, datasets under public/ (served and copied
// as they are), everything else bundled into dist/.
export default defineConfig({
  root: '.',
  publicDir: 'public',
  // pages, not a single-page app: a missing file is a 404, never index.html
  appType: 'mpa',
  base: './',
  plugins: [securityHeaders(), folderIndexes(), x3domVendor(), contentSecurityPolicy()],
  server: { port: 5173, strictPort: false },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 2000,
    rollupOptions: {
      input: { index: 'index.html', slices: 'slices.html', hybrid: 'hybrid.html' },
    },
  },
});
