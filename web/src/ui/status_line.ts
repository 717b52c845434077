/**
 * The status line under the view: the scene's caption, loading progress (text, and a bar
 * for downloads such as the controller networks), warnings (bad URL parameters, divergence
 * resets, a network file that failed to load) and errors. Never leaves the user with a silent blank page.
 */
export type StatusLevel = 'info' | 'caption' | 'warning' | 'error';

/** Most messages kept on screen; older ones scroll away. */
const MAX_LINES = 5;

export class StatusLine {
  private info: string | null = null;
  private caption: string | null = null;
  private download: { label: string; fraction: number } | null = null;
  private readonly lines: { level: StatusLevel; text: string }[] = [];

  constructor(private readonly element: HTMLElement) {}

  /** Replace the transient progress text (e.g. "Loading physics…"); null clears it. */
  setInfo(text: string | null): void {
    this.info = text;
    this.render();
  }

  /**
   * A download's progress bar: `label` (e.g. "Loading the controller networks") and the
   * fraction received (0…1); null removes it.
   */
  setProgress(label: string | null, fraction = 0): void {
    this.download = label === null ? null : { label, fraction: Math.min(1, Math.max(0, fraction)) };
    this.render();
  }

  /** The scene's caption (what to watch for), shown first until dismissed; null clears it. */
  setCaption(text: string | null): void {
    this.caption = text;
    this.render();
  }

  /** Add a lasting warning or error line (a repeat of the last line is not duplicated). */
  add(level: 'warning' | 'error', text: string): void {
    const last = this.lines[this.lines.length - 1];
    if (last && last.level === level && last.text === text) return;
    this.lines.push({ level, text });
    if (this.lines.length > MAX_LINES) this.lines.shift();
    this.render();
  }

  private render(): void {
    const rows = this.lines.map((line) => {
      const div = row(line.level, line.text);
      div.append(
        this.dismissButton(() => {
          const index = this.lines.indexOf(line);
          if (index >= 0) this.lines.splice(index, 1);
        }),
      );
      return div;
    });
    if (this.caption !== null) {
      const div = row('caption', this.caption);
      div.append(this.dismissButton(() => (this.caption = null)));
      rows.unshift(div);
    }
    if (this.info !== null) rows.push(row('info', this.info));
    if (this.download !== null) rows.push(progressRow(this.download.label, this.download.fraction));
    this.element.replaceChildren(...rows);
    this.element.hidden = rows.length === 0;
  }

  /** A small × that removes one line (a warning stays in state().warnings). */
  private dismissButton(remove: () => void): HTMLButtonElement {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'status-dismiss';
    button.textContent = '×';
    button.setAttribute('aria-label', 'Dismiss this message');
    button.addEventListener('click', () => {
      remove();
      this.render();
    });
    return button;
  }
}

function row(level: StatusLevel, text: string): HTMLElement {
  const div = document.createElement('div');
  div.className = `status-${level}`;
  const message = document.createElement('span');
  const prefix = level === 'error' ? 'Error: ' : level === 'warning' ? 'Warning: ' : '';
  message.textContent = `${prefix}${text}`;
  div.append(message);
  return div;
}

function progressRow(label: string, fraction: number): HTMLElement {
  const div = row('info', `${label}… ${Math.round(100 * fraction)}%`);
  div.classList.add('status-progress');
  const bar = document.createElement('progress');
  bar.max = 1;
  bar.value = fraction;
  bar.setAttribute('aria-label', label);
  div.append(bar);
  return div;
}
