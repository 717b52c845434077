/**
 * Buttons and keyboard shortcuts. Keys are bound to the canvas (focusable,
 * tabindex=0), not to `document`, so a page that embeds the app keeps its own keys:
 *   Space          pause / resume
 *   . or →         one physics step
 *   r              reset to the initial pose
 */

/** What the controls can ask of the app. Each may throw; errors go to `onError`. */
export interface Commands {
  togglePause(): void;
  stepOnce(): void;
  reset(): void;
  onError(error: unknown): void;
}

export interface ControlElements {
  canvas: HTMLCanvasElement;
  pauseButton: HTMLButtonElement;
  stepButton: HTMLButtonElement;
  resetButton: HTMLButtonElement;
}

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
  // Orbit dragging does not focus a canvas by itself; focus it so the keys work after a click.
  canvas.addEventListener('pointerdown', () => canvas.focus({ preventScroll: true }));
  canvas.addEventListener('keydown', (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey) return; // leave browser shortcuts alone
    const action = keyAction(event.key);
    if (action === null) return;
    event.preventDefault(); // Space would scroll the page
    guarded(() => commands[action]())();
  });
}

/** Which command a key triggers, or null. Exported for tests. */
export function keyAction(key: string): 'togglePause' | 'stepOnce' | 'reset' | null {
  switch (key) {
    case ' ':
      return 'togglePause';
    case '.':
    case 'ArrowRight':
      return 'stepOnce';
    case 'r':
    case 'R':
      return 'reset';
    default:
      return null;
  }
}
