// Headless Chromium (the system's, through puppeteer-core) on SwiftShader, and a static file
// server for the pages it renders. Used by the render benchmark and the browser tests.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const CHROME = process.env.CHROME_PATH || '/usr/bin/chromium';

export function launchBrowser() {
  return puppeteer.launch({
    executablePath: CHROME,
    headless: true,
    args: [
      '--no-sandbox',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      '--force-device-scale-factor=1',
    ],
  });
}

const TYPES = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.png': 'image/png',
  '.x3d': 'model/x3d+xml',
  '.svg': 'image/svg+xml',
};

/** Serves folders under URL prefixes ({ '/x3dom/': dir, '/': dir }) on 127.0.0.1. */
export async function serve(routes) {
  const prefixes = Object.keys(routes).sort((a, b) => b.length - a.length);
  // the paths asked for, in order (a test can tell what a page fetched from this site)
  const requests = [];
  const server = http.createServer((request, response) => {
    requests.push(request.url);
    const url = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    const prefix = prefixes.find((p) => url.startsWith(p));
    const file = prefix ? path.resolve(routes[prefix], `.${url.slice(prefix.length - 1)}`) : null;
    if (!file || !file.startsWith(path.resolve(routes[prefix]))) {
      response.writeHead(404).end();
      return;
    }
    fs.readFile(file, (error, body) => {
      if (error) {
        response.writeHead(404).end();
        return;
      }
      response.writeHead(200, {
        'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream',
        // pages on the Vite server read data from here, another origin
        'access-control-allow-origin': '*',
      });
      response.end(body);
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return {
    origin: `http://127.0.0.1:${server.address().port}`,
    requests,
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}

/**
 * Lets the benchmark page (tools/bench/render.html) of `page` open datasets of `origins` without
 * asking, as the automation that opens it says so before the page starts (a link cannot).
 */
export function trustDatasetOrigins(page, origins) {
  return page.evaluateOnNewDocument((list) => {
    globalThis.canyonTrustedOrigins = list;
  }, origins);
}
