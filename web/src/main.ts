/**
 * Entry point of the app page (web/index.html): the page's URL parameters, one app mounted
 * in the document (app/mount.ts), and its page API as `window.homunculus` (docs/api.md).
 */
import './ui/style.css';
import { APP_MARKUP } from './app/markup';
import { mountApp } from './app/mount';
import { parseParams } from './app/params';
import { SCENE_NAMES } from './scenes/index';

/** Where the controller networks are, relative to the page (public/models/ in the source). */
const MODELS_URL = 'models/';

const host = document.getElementById('app') ?? document.body;
host.innerHTML = APP_MARKUP;
const { params, problems } = parseParams(location.search, SCENE_NAMES);
const app = mountApp(
  { root: document, host },
  {
    params,
    problems,
    modelsUrl: MODELS_URL,
    openScene: (name) => {
      const url = new URL(window.location.href);
      url.searchParams.set('scene', name);
      window.location.assign(url);
    },
  },
);
window.homunculus = app.pageApi.api;
window.addEventListener('error', (event) => app.reporter.error(event.error ?? event.message));
window.addEventListener('unhandledrejection', (event) => app.reporter.error(event.reason));
