/**
 * Entry point of the app page (web/index.html): one app mounted in the page from its URL
 * parameters (app/page.ts, app/mount.ts), its page API as `window.homunculus` (docs/api.md).
 */
import './ui/style.css';
import { mountPage } from './app/page';

mountPage();
