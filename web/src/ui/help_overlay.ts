/**
 * The `?` overlay: the keyboard and mouse shortcuts (ui/controls.ts SHORTCUTS, in the markup).
 * Opens from the toolbar's ? button or the ? key; Escape, the × or ? again closes it and
 * gives the focus back to the 3-D view.
 */
export class HelpOverlay {
  constructor(
    private readonly dialog: HTMLElement,
    private readonly closeButton: HTMLButtonElement,
    private readonly openButton: HTMLButtonElement,
    private readonly view: HTMLElement,
  ) {
    openButton.addEventListener('click', () => this.toggle());
    closeButton.addEventListener('click', () => this.close());
    dialog.addEventListener('keydown', (event) => {
      if (event.key === 'Escape' || event.key === '?') {
        event.preventDefault();
        this.close();
      }
    });
    openButton.setAttribute('aria-expanded', 'false');
  }

  get isOpen(): boolean {
    return !this.dialog.hidden;
  }

  toggle(): void {
    if (this.isOpen) this.close();
    else this.open();
  }

  open(): void {
    this.dialog.hidden = false;
    this.openButton.setAttribute('aria-expanded', 'true');
    this.closeButton.focus();
  }

  close(): void {
    if (!this.isOpen) return;
    this.dialog.hidden = true;
    this.openButton.setAttribute('aria-expanded', 'false');
    this.view.focus({ preventScroll: true });
  }
}
