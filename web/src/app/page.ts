/**
 * One app filling a whole page (web/index.html, web/embed.html): the app's markup in the
 * page's #app, the page's URL parameters, `openScene` as a reload with ?scene=, the page API as
 * `window.homunculus` and the page's uncaught errors in its status line. The
 * <homunculus-sim> element mounts its apps itself (embed/homunculus_sim.ts).
 */
import { APP_MARKUP } from './markup';
import { mountApp, type MountedApp } from './mount';
import { parseParams } from './params';
import { SCENE_NAMES } from '../scenes/index';

/** Where the controller networks are, relative to the page (public/models/ in the source). */
const MODELS_URL = 'models/';

/** Whether the reader asks for reduced motion (then nothing starts moving by itself). */
export function prefersReducedMotion(): boolean {
  return globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches === true;
}

/** Mount the page's app from `query` (default the page's URL parameters). */
export function mountPage(query: URLSearchParams = new URLSearchParams(location.search), autoplay = true): MountedApp {
  const host = document.getElementById('app') ?? document.body;
  host.innerHTML = APP_MARKUP;
  const { params, problems } = parseParams(query, SCENE_NAMES);
  const app = mountApp(
    { root: document, host },
    {
      params,
      problems,
      modelsUrl: MODELS_URL,
      openScene: (name) => {
        const url = new URL(location.href);
        url.searchParams.set('scene', name);
        location.assign(url);
      },
      autoplay,
      persistLayout: true,
    },
  );
  window.homunculus = app.pageApi.api;
  window.addEventListener('error', (event) => app.reporter.error(event.error ?? event.message));
  window.addEventListener('unhandledrejection', (event) => app.reporter.error(event.reason));
  return app;
}
