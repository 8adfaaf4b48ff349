// The content security policy of Canyon's pages: scripts only from the page's own site, never
// inline or evaluated. x3dom turns "on…" attributes of scene nodes into functions with
// `new Function`, so markup from data (an inlined buildings.x3d) could otherwise run; images and
// fetches may come from other sites, for datasets a user chose to open there (and data: and
// blob: URLs, which x3dom requests to read the textures a page makes, such as the sections'
// pictures, or a volume a page built in memory).
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob: http: https:",
  "connect-src 'self' data: blob: http: https: ws: wss:",
  "worker-src 'self' blob: data:",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

/**
 * The headers a server of Canyon's pages sends with every response (the dev server does). Only a
 * header can carry `frame-ancestors`: without it any site could frame the viewer and place its
 * "Open it?" button under a click of its own. A static host of dist/ should send the same.
 */
export const SECURITY_HEADERS = {
  'Content-Security-Policy': `${CONTENT_SECURITY_POLICY}; frame-ancestors 'self'`,
  'X-Frame-Options': 'SAMEORIGIN',
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'same-origin',
};
