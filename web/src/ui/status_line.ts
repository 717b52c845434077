/**
 * The status line under the view: loading progress, warnings (bad URL parameters,
 * divergence resets) and errors. Never leaves the user with a silent blank page.
 */
export type StatusLevel = 'info' | 'warning' | 'error';

/** Most messages kept on screen; older ones scroll away. */
const MAX_LINES = 5;

export class StatusLine {
  private info: string | null = null;
  private readonly lines: { level: StatusLevel; text: string }[] = [];

  constructor(private readonly element: HTMLElement) {}

  /** Replace the transient progress text (e.g. "Loading physics…"); null clears it. */
  setInfo(text: string | null): void {
    this.info = text;
    this.render();
  }

  /** Add a lasting warning or error line (a repeat of the last line is not duplicated). */
  add(level: Exclude<StatusLevel, 'info'>, text: string): void {
    const last = this.lines[this.lines.length - 1];
    if (last && last.level === level && last.text === text) return;
    this.lines.push({ level, text });
    if (this.lines.length > MAX_LINES) this.lines.shift();
    this.render();
  }

  private render(): void {
    const rows = this.lines.map(({ level, text }) => row(level, text));
    if (this.info !== null) rows.push(row('info', this.info));
    this.element.replaceChildren(...rows);
    this.element.hidden = rows.length === 0;
  }
}

function row(level: StatusLevel, text: string): HTMLElement {
  const div = document.createElement('div');
  div.className = `status-${level}`;
  div.textContent = level === 'info' ? text : `${level === 'error' ? 'Error' : 'Warning'}: ${text}`;
  return div;
}
