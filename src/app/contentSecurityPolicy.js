// The content security policy of Canyon's pages: scripts only from the page's own site, never
// inline or evaluated. x3dom turns "on…" attributes of scene nodes into functions with
// `new Function`, so markup from data (an inlined buildings.x3d) could otherwise run; images and
// fetches may come from other sites, for datasets a user chose to open there (and data: URLs,
// which x3dom requests to read the textures the page makes, such as the sections' pictures).
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob: http: https:",
  "connect-src 'self' data: http: https: ws: wss:",
  "worker-src 'self' blob: data:",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');
