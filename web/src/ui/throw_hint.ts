/**
 * The first-load hint: how to throw a ball, in the bottom band beside the status line, until
 * it is dismissed or a ball is thrown (remembered by ui/layout.ts, so it shows once).
 */
import type { Layout } from './layout';

/** The hint where plain drags throw (the Cannon scene) and where Shift-drags do. */
export function throwHintText(plainDragThrows: boolean, touch: boolean): string {
  const gesture = plainDragThrows ? (touch ? 'Drag with one finger' : 'Drag from anywhere') : 'Shift-drag from anywhere';
  const orbit = plainDragThrows ? (touch ? ' Two fingers turn and zoom the view.' : ' Right-drag turns the view; the wheel zooms.') : '';
  return `${gesture} toward the human to throw a ball: the arrow shows its path, and the faster you move at release, the harder it flies.${orbit} Press ? for all the keys.`;
}

export class ThrowHint {
  constructor(
    private readonly element: HTMLElement,
    private readonly layout: Layout,
    text: string,
    /** Runs when the hint goes away (the bottom band shrinks: the framing follows). */
    private readonly onChange: () => void,
  ) {
    if (layout.state.hintDismissed === true) {
      element.hidden = true;
      return;
    }
    const message = document.createElement('span');
    message.textContent = text;
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'status-dismiss';
    close.textContent = '×';
    close.setAttribute('aria-label', 'Dismiss the throwing hint');
    close.addEventListener('click', () => this.dismiss());
    element.replaceChildren(message, close);
    element.hidden = false;
  }

  /** Hide it for good (the close button, or the first throw). */
  dismiss(): void {
    if (this.element.hidden) return;
    this.element.hidden = true;
    this.layout.dismissHint();
    this.onChange();
  }
}
