// dist/canyon.js for any page: x3dom (the npm core build) followed by Canyon's nodes and
// renderer as one classic script, and dist/canyon.css. A page then needs only
// <script src="canyon.js"></script> to use <VolumeData> markup.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

export async function buildLibrary(outDir = path.join(root, 'dist')) {
  const temporary = fs.mkdtempSync(path.join(root, '.canyon-library-'));
  try {
    await build({
      root,
      configFile: false,
      logLevel: 'warn',
      publicDir: false,
      build: {
        outDir: temporary,
        emptyOutDir: true,
        minify: true,
        lib: {
          entry: path.join(root, 'src/canyon.js'),
          formats: ['iife'],
          name: 'Canyon',
          fileName: () => 'canyon-nodes.js',
        },
      },
    });
    fs.mkdirSync(outDir, { recursive: true });
    const x3dom = fs.readFileSync(path.join(root, 'node_modules/x3dom/x3dom.js'), 'utf8');
    const nodes = fs.readFileSync(path.join(temporary, 'canyon-nodes.js'), 'utf8');
    const banner = `/* Canyon: x3dom ${JSON.parse(fs.readFileSync(path.join(root, 'node_modules/x3dom/package.json'), 'utf8')).version} (MIT/GPL, x3dom.org) with Canyon's volume nodes */\n`;
    fs.writeFileSync(path.join(outDir, 'canyon.js'), `${banner}${x3dom}\n;\n${nodes}`);
    fs.copyFileSync(
      path.join(root, 'node_modules/x3dom/x3dom.css'),
      path.join(outDir, 'canyon.css'),
    );
  } finally {
    fs.rmSync(temporary, { recursive: true, force: true });
  }
}
