/**
 * The picked muscle's card: name, group, length (m), force (N) and activation, refreshed
 * every frame while a muscle is picked; a × closes it (and drops the pick).
 */
import type { MuscleInfo } from '../sim/muscle_info';

/** The rows of the card, as label → text (exported for tests). */
export function muscleInfoRows(info: MuscleInfo): [string, string][] {
  return [
    ['group', info.groupActive ? info.group : `${info.group} (switched off)`],
    ['length', `${info.length.toFixed(3)} m`],
    ['force', `${info.force.toFixed(1)} N`],
    ['activation', `${info.activation.toFixed(3)} (voluntary ${info.voluntary.toFixed(3)})`],
  ];
}

export class MuscleInfoPanel {
  private readonly title: HTMLElement;
  private readonly table: HTMLElement;

  constructor(
    private readonly element: HTMLElement,
    onClose: () => void,
  ) {
    element.hidden = true;
    this.title = document.createElement('strong');
    this.title.className = 'muscle-name';
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'status-dismiss';
    close.textContent = '×';
    close.setAttribute('aria-label', 'Close the muscle card');
    close.addEventListener('click', onClose);
    const header = document.createElement('div');
    header.className = 'muscle-header';
    header.append(this.title, close);
    this.table = document.createElement('dl');
    element.append(header, this.table);
  }

  /** Show `info`, or hide the card for null. */
  show(info: MuscleInfo | null): void {
    this.element.hidden = info === null;
    if (info === null) return;
    this.title.textContent = info.name;
    this.element.dataset.muscle = info.name;
    const cells = muscleInfoRows(info).flatMap(([label, text]) => {
      const dt = document.createElement('dt');
      dt.textContent = label;
      const dd = document.createElement('dd');
      dd.textContent = text;
      return [dt, dd];
    });
    this.table.replaceChildren(...cells);
  }
}
