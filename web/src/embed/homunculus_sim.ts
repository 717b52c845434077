/**
 * `<homunculus-sim>`: the app as a custom element for course pages (docs/embedding.md). Each
 * element runs its own simulation in its own shadow root (app/mount.ts), so several share a
 * page, and the keyboard shortcuts act on the focused one only (they listen on its canvas).
 *
 *   <script type="module" src="…/homunculus-sim.js"></script>
 *   <homunculus-sim scene="cannon" controller="dnn" panels="retina" speed="1" autoplay></homunculus-sim>
 *
 * Attributes (validated as the app page's URL parameters are, app/params.ts: a bad value is
 * named in the element's status line and the default used; a change remounts the element):
 * scene, controller (dnn | oracle | none), panels (retina, map, plots, or none), skin (1 | 0:
 * the translucent skin), speed (0.1–2), renderer (auto | webgpu | webgl2), autoplay (present:
 * run at once, unless the reader asks for reduced motion), models (the models directory;
 * default `models/` beside this module).
 *
 * The page API (docs/api.md) is the element's: `element.ready`, and every method of
 * `window.homunculus` on the app page, on the element itself once it is connected
 * (`element.state()`, `element.fireCannon()`, …; `element.api` is the object). Its events
 * ('contact', 'miss', 'warning', 'error') are DOM events of the element too, with the page
 * API's object as `detail`. It suspends while scrolled out of view or while the tab is hidden.
 */
import appCss from '../ui/style.css?inline';
// lil-gui styles its panels from <head>, which a shadow root does not see; its package does not
// export the stylesheet, so the file is imported by path.
import guiCss from '../../../node_modules/lil-gui/dist/lil-gui.css?inline';
import { EVENT_NAMES } from '../app/events';
import { APP_MARKUP } from '../app/markup';
import { mountApp, type AppLifetime, type MountedApp } from '../app/mount';
import { prefersReducedMotion } from '../app/page';
import type { HomunculusApi } from '../app/page_api';
import { parseParams } from '../app/params';
import { SCENE_NAMES } from '../scenes/index';

/** The attributes the element reads (module header). */
export const ELEMENT_ATTRIBUTES = ['scene', 'controller', 'panels', 'skin', 'speed', 'renderer', 'autoplay', 'models'] as const;

/** The element's own layout: it is a box of the page's flow, and the app fills it. */
const HOST_CSS = `
:host { display: block; position: relative; width: 100%; height: 480px; overflow: hidden; contain: content;
  font: 14px/1.4 system-ui, -apple-system, 'Segoe UI', sans-serif; color: #1d232b; background: #dfe6ee; }
:host([hidden]) { display: none; }
`;

/** The models beside the built module (`dist/models/`); the dev server serves public/ at its root. */
function defaultModelsUrl(): string {
  return import.meta.env.DEV ? new URL('/models/', location.href).href : new URL(/* @vite-ignore */ './models/', import.meta.url).href;
}

export class HomunculusSimElement extends HTMLElement {
  static readonly observedAttributes = ELEMENT_ATTRIBUTES;
  /** The running app, or null while disconnected. */
  private app: MountedApp | null = null;
  private lifetime: Promise<AppLifetime | null> = Promise.resolve(null);
  private inView = true;
  /** The restart after an attribute change, while it runs. */
  private remounting: Promise<void> | null = null;
  private readonly observer: IntersectionObserver | null;
  private readonly onVisibility = () => void this.applyRunning();

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = `${guiCss}\n${appCss}\n${HOST_CSS}`;
    root.append(style);
    this.observer =
      typeof IntersectionObserver === 'undefined'
        ? null
        : new IntersectionObserver((entries) => {
            this.inView = entries.some((e) => e.isIntersecting);
            void this.applyRunning();
          });
  }

  /** The element's page API (docs/api.md), or null while it is not connected. */
  get api(): HomunculusApi | null {
    return this.app?.pageApi.api ?? null;
  }

  /**
   * Resolves once the element's app is ready (`homunculus.ready`; after an attribute change,
   * the restarted one's); rejects when it cannot start.
   */
  get ready(): Promise<void> {
    if (this.remounting !== null) return this.remounting.then(() => this.ready);
    return this.api?.ready ?? Promise.reject(new Error('<homunculus-sim> is not connected to a document'));
  }

  connectedCallback(): void {
    this.mount();
    this.observer?.observe(this);
    document.addEventListener('visibilitychange', this.onVisibility);
  }

  disconnectedCallback(): void {
    this.observer?.disconnect();
    document.removeEventListener('visibilitychange', this.onVisibility);
    void this.unmount();
  }

  attributeChangedCallback(_name: string, old: string | null, value: string | null): void {
    if (old === value || (this.app === null && this.remounting === null)) return;
    // One restart for any number of changes in a row: the last values win.
    this.remounting ??= Promise.resolve()
      .then(() => this.unmount())
      .then(() => {
        this.remounting = null;
        if (this.isConnected) this.mount();
      });
  }

  private mount(): void {
    if (this.app !== null) return;
    const root = this.shadowRoot!;
    const host = document.createElement('div');
    host.id = 'app';
    host.innerHTML = APP_MARKUP;
    root.append(host);
    const query = new URLSearchParams();
    for (const name of ['scene', 'controller', 'panels', 'skin', 'speed', 'renderer'] as const) {
      const value = this.getAttribute(name);
      if (value !== null) query.set(name, value);
    }
    const { params, problems } = parseParams(query, SCENE_NAMES, 'the <homunculus-sim> attributes');
    const app = mountApp(
      { root, host },
      {
        params,
        problems,
        modelsUrl: this.getAttribute('models') ?? defaultModelsUrl(),
        openScene: (name) => this.setAttribute('scene', name),
        autoplay: this.hasAttribute('autoplay') && !prefersReducedMotion(),
      },
    );
    this.app = app;
    for (const event of EVENT_NAMES) {
      app.pageApi.api.on(event, (detail) => this.dispatchEvent(new CustomEvent(event, { detail })));
    }
    // The page API's methods on the element itself.
    const api = app.pageApi.api as unknown as Record<string, unknown>;
    for (const [key, value] of Object.entries(api)) {
      if (typeof value === 'function' && !(key in HTMLElement.prototype)) {
        Object.defineProperty(this, key, { value: (value as (...a: unknown[]) => unknown).bind(api), configurable: true });
      }
    }
    this.lifetime = app.started.then(
      (lifetime) => {
        void this.applyRunning();
        return lifetime;
      },
      () => null,
    );
  }

  private async unmount(): Promise<void> {
    const app = this.app;
    if (app === null) return;
    this.app = null;
    const lifetime = await this.lifetime;
    await lifetime?.dispose();
    for (const key of Object.keys(app.pageApi.api)) {
      if (Object.getOwnPropertyDescriptor(this, key)?.configurable) delete (this as unknown as Record<string, unknown>)[key];
    }
    this.shadowRoot?.getElementById('app')?.remove();
  }

  /** Draw and step only while the element is in view and the tab is visible. */
  private async applyRunning(): Promise<void> {
    const lifetime = await this.lifetime;
    if (lifetime === null) return;
    if (this.inView && document.visibilityState !== 'hidden') lifetime.resume();
    else lifetime.suspend();
  }
}

/** Define `<homunculus-sim>` (once; a second definition under the same name is left alone). */
export function defineHomunculusSim(name = 'homunculus-sim'): void {
  if (customElements.get(name) === undefined) customElements.define(name, HomunculusSimElement);
}
