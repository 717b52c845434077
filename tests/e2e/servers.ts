/** Where the e2e servers listen (shared by playwright.config.ts and the specs). */
export const DEV_PORT = Number(process.env.E2E_DEV_PORT ?? 4173);
export const DIST_PORT = Number(process.env.E2E_DIST_PORT ?? 4174);
/** The built site is mounted under this sub-path, as a course page would. */
export const DIST_PREFIX = '/sub/path/homunculus/';
export const DEV_URL = `http://127.0.0.1:${DEV_PORT}/`;
export const DIST_URL = `http://127.0.0.1:${DIST_PORT}${DIST_PREFIX}`;
