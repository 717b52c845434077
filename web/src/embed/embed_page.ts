/**
 * The iframe page, `embed.html?scene=…&controller=…&panels=…&speed=…&origins=…`
 * (docs/embedding.md): the app with minimal chrome (no control panel), its parameters
 * validated as the app page's are (a bad value is named in the status line and the default
 * used), and the page API over `postMessage` to the embedding window (message_protocol.ts:
 * the messages, the origin rules, the answers).
 */
import '../ui/style.css';
import { mountPage, prefersReducedMotion } from '../app/page';
import { createMessageHandler } from './message_protocol';

const query = new URLSearchParams(location.search);
const origins = (query.get('origins') ?? '').split(',').map((o) => o.trim()).filter((o) => o !== '');
query.delete('origins');
const app = mountPage(query, !prefersReducedMotion());

const handle = createMessageHandler({ api: app.pageApi.api, parent: window.parent, self: window, ownOrigin: location.origin, allowedOrigins: origins });
window.addEventListener('message', (event: MessageEvent) => void handle(event));
