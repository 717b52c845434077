/**
 * Buttons, keyboard shortcuts and click picking. Keys are bound to the canvas (focusable,
 * tabindex=0), not to `document`, so a page that embeds the app keeps its own keys:
 *   Space          pause / resume
 *   . or →         one physics step
 *   r              reset to the initial pose
 *   m              muscles shown / hidden
 *   y              photoreceptor rays shown / hidden
 *   p              live plots shown / hidden
 *   f              frame the human (the camera fits it, and the scene's subject, in view)
 *   ?              the keyboard and mouse shortcuts
 * A click (press and release without dragging the orbit camera) picks the muscle under it.
 */

/** The shortcuts as the help overlay lists them: keys, what they do. */
export const SHORTCUTS: ReadonlyArray<readonly [string, string]> = [
  ['Space', 'pause or resume'],
  ['. or →', 'one physics step'],
  ['R', 'reset to the initial pose'],
  ['F', 'frame the human'],
  ['M', 'show or hide the muscles'],
  ['Y', 'show or hide the photoreceptor rays'],
  ['P', 'show or hide the live plots'],
  ['?', 'this list'],
  ['Drag', 'throw a ball where throwing is on (Cannon scene); else turn the view'],
  ['Shift-drag', 'throw a ball in any scene'],
  ['Right-drag, two fingers', 'turn the view while throwing is on'],
  ['Wheel, pinch', 'zoom'],
  ['Click', 'pick a muscle: its length, force and activation'],
];

/** What the controls can ask of the app. Each may throw; errors go to `onError`. */
export interface Commands {
  togglePause(): void;
  stepOnce(): void;
  reset(): void;
  toggleMuscles(): void;
  toggleRays(): void;
  togglePlots(): void;
  frameHuman(): void;
  toggleHelp(): void;
  /** Pick at canvas point (x, y), CSS px from its top-left corner. */
  pick(x: number, y: number): void;
  onError(error: unknown): void;
}

export interface ControlElements {
  canvas: HTMLCanvasElement;
  pauseButton: HTMLButtonElement;
  stepButton: HTMLButtonElement;
  resetButton: HTMLButtonElement;
}

/** A press that moves less than this (px) before release is a click, not an orbit drag. */
export const CLICK_SLOP_PX = 4;

export function bindControls(elements: ControlElements, commands: Commands): void {
  const guarded = (command: () => void) => () => {
    try {
      command();
    } catch (error) {
      commands.onError(error);
    }
  };
  elements.pauseButton.addEventListener('click', guarded(() => commands.togglePause()));
  elements.stepButton.addEventListener('click', guarded(() => commands.stepOnce()));
  elements.resetButton.addEventListener('click', guarded(() => commands.reset()));

  const { canvas } = elements;
  let press: { x: number; y: number } | null = null;
  // Orbit dragging does not focus a canvas by itself; focus it so the keys work after a click.
  canvas.addEventListener('pointerdown', (event) => {
    canvas.focus({ preventScroll: true });
    press = event.button === 0 ? { x: event.offsetX, y: event.offsetY } : null;
  });
  canvas.addEventListener('pointerup', (event) => {
    const start = press;
    press = null;
    if (start === null || Math.hypot(event.offsetX - start.x, event.offsetY - start.y) > CLICK_SLOP_PX) return;
    guarded(() => commands.pick(event.offsetX, event.offsetY))();
  });
  canvas.addEventListener('keydown', (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey) return; // leave browser shortcuts alone
    const action = keyAction(event.key);
    if (action === null) return;
    event.preventDefault(); // Space would scroll the page
    guarded(() => commands[action]())();
  });
}

type KeyCommand = 'togglePause' | 'stepOnce' | 'reset' | 'toggleMuscles' | 'toggleRays' | 'togglePlots' | 'frameHuman' | 'toggleHelp';

/** Which command a key triggers, or null. Exported for tests. */
export function keyAction(key: string): KeyCommand | null {
  switch (key) {
    case ' ':
      return 'togglePause';
    case '.':
    case 'ArrowRight':
      return 'stepOnce';
    case 'r':
    case 'R':
      return 'reset';
    case 'm':
    case 'M':
      return 'toggleMuscles';
    case 'y':
    case 'Y':
      return 'toggleRays';
    case 'p':
    case 'P':
      return 'togglePlots';
    case 'f':
    case 'F':
      return 'frameHuman';
    case '?':
      return 'toggleHelp';
    default:
      return null;
  }
}
