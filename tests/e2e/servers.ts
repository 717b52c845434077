/** Where the e2e servers listen (shared by playwright.config.ts and the specs). */
export const DEV_PORT = Number(process.env.E2E_DEV_PORT ?? 4173);
export const DIST_PORT = Number(process.env.E2E_DIST_PORT ?? 4174);
/** The built site is mounted under this sub-path, as a course page would. */
export const DIST_PREFIX = '/sub/path/homunculus/';
export const DEV_URL = `http://127.0.0.1:${DEV_PORT}/`;
export const DIST_URL = `http://127.0.0.1:${DIST_PORT}${DIST_PREFIX}`;
/** The built site again, every page under a strict Content-Security-Policy (embed.spec.ts). */
export const CSP_PORT = Number(process.env.E2E_CSP_PORT ?? 4175);
export const STRICT_CSP = "script-src 'self' 'wasm-unsafe-eval'; object-src 'none'; base-uri 'none'";
export const CSP_URL = `http://127.0.0.1:${CSP_PORT}${DIST_PREFIX}`;
