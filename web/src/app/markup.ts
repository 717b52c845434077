/**
 * The app's markup inside its container (the app page's <main id="app">, or the
 * <homunculus-sim> element's shadow root), by the ids app/mount.ts looks up. One copy, so the
 * page and the element cannot drift apart.
 *
 * The 3-D view fills the container; the panels sit over it in a grid (ui/style.css): a left
 * dock (toolbar, picked muscle, plots), a right dock (control panel, muscle legend, retina
 * panels), a bottom band (hint, status line) and, between them, the empty #stage-area the
 * camera frames the human in (render/framing.ts), so no panel covers the human.
 */
import { SHORTCUTS } from '../ui/controls';

const shortcutRows = SHORTCUTS.map(([keys, what]) => `<dt>${keys}</dt><dd>${what}</dd>`).join('');

export const APP_MARKUP = `
<canvas id="view" tabindex="0" aria-label="3D view of the seated human; press ? for the keyboard shortcuts" aria-describedby="view-description"></canvas>
<p id="view-description" class="visually-hidden" aria-live="polite"></p>
<div id="overlay">
  <div id="dock-left" class="dock">
    <div id="toolbar" role="toolbar" aria-label="Simulation controls">
      <button id="pause" type="button" aria-pressed="false" title="Pause / resume (Space)">Pause</button>
      <button id="step" type="button" title="One physics step (. or →)">Step</button>
      <button id="reset" type="button" title="Back to the initial pose (R)">Reset</button>
      <button id="frame" type="button" title="Frame the human (F)">Frame</button>
      <button id="help-button" type="button" aria-haspopup="dialog" aria-controls="help" title="Keyboard shortcuts (?)">?</button>
      <span id="sim-time" class="readout">t = 0.000 s</span>
      <span id="fps" class="readout">– fps</span>
      <span id="resets" class="readout badge resets" title="Divergence resets: the simulation blew up and went back to its last good pose (the status line says when)" hidden></span>
      <span id="renderer-label" class="readout badge" title="Active graphics backend">…</span>
    </div>
    <section id="muscle-info" class="card" aria-label="Picked muscle" hidden></section>
    <section class="panel" data-panel="plots">
      <button type="button" class="panel-header" aria-expanded="true" aria-controls="plots">Live plots</button>
      <div id="plots" role="group" aria-label="Live plots over the last 10 s of simulated time" hidden></div>
    </section>
  </div>
  <div id="stage-area" aria-hidden="true"></div>
  <div id="dock-right" class="dock">
    <div id="gui"></div>
    <section class="panel" data-panel="legend">
      <button type="button" class="panel-header" aria-expanded="true" aria-controls="legend-slot">Muscle colours</button>
      <div id="legend-slot"></div>
    </section>
    <section class="panel" data-panel="retina">
      <button type="button" class="panel-header" aria-expanded="true" aria-controls="retina-panels">What the eyes see</button>
      <div id="retina-panels" role="group" aria-label="What the eyes see"></div>
    </section>
  </div>
  <div id="bottom-band">
    <div id="hint" role="note" hidden></div>
    <div id="status" role="status" aria-live="polite"></div>
  </div>
</div>
<div id="help" role="dialog" aria-modal="false" aria-labelledby="help-title" hidden>
  <div class="help-header"><h2 id="help-title">Keyboard and mouse</h2><button id="help-close" type="button" aria-label="Close the shortcuts">×</button></div>
  <dl>${shortcutRows}</dl>
</div>
`;
