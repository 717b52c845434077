/**
 * The app's markup inside its container (the app page's <main id="app">, or the
 * <homunculus-sim> element's shadow root): the 3-D view, the toolbar, the control panel's
 * slot, the muscle card, the retina panels, the plots and the status line, by the ids
 * app/mount.ts looks up. One copy, so the page and the element cannot drift apart.
 */
export const APP_MARKUP = `
<canvas id="view" tabindex="0" aria-label="3D view of the seated human. Space: pause or resume; period or right arrow: step; R: reset; M: muscles; Y: photoreceptor rays; P: live plots. Click a muscle to see its length, force and activation."></canvas>
<div id="toolbar" role="toolbar" aria-label="Simulation controls">
  <button id="pause" type="button" aria-pressed="false" title="Pause / resume (Space)">Pause</button>
  <button id="step" type="button" title="One physics step (. or →)">Step</button>
  <button id="reset" type="button" title="Back to the initial pose (R)">Reset</button>
  <span id="sim-time" class="readout">t = 0.000 s</span>
  <span id="fps" class="readout">– fps</span>
  <span id="renderer-label" class="readout badge" title="Active graphics backend">…</span>
</div>
<div id="gui"></div>
<section id="muscle-info" class="card" aria-label="Picked muscle" hidden></section>
<div id="retina-panels" aria-label="What the eyes see"></div>
<section id="plots" aria-label="Live plots over the last 10 s of simulated time" hidden></section>
<div id="status" role="status" aria-live="polite"></div>

`;
