/**
 * The settings panel (lil-gui), bound to the one params object of ViewController: display
 * toggles (muscles, photoreceptor rays, gaze lines, retina panels) and a checkbox per muscle
 * group (on / deactivated). Controllers `listen()`, so changes made by keys, the page API
 * or a scene's timeline show up here too.
 */
import GUI from 'lil-gui';
import type { DisplayParams } from '../display';

export interface GuiBindings {
  display: DisplayParams;
  groups: Record<string, boolean>;
  onDisplayChange(): void;
  onGroupChange(group: string, active: boolean): void;
  onError(error: unknown): void;
}

const DISPLAY_LABELS: Record<keyof DisplayParams, string> = {
  muscles: 'muscles (m)',
  photoreceptorRays: 'photoreceptor rays (y)',
  gazeLines: 'gaze lines',
  retinaPanels: 'retina panels',
};

export function createGui(container: HTMLElement, bindings: GuiBindings): GUI {
  const gui = new GUI({ container, title: 'View', width: 220 });
  const guarded = (action: () => void) => {
    try {
      action();
    } catch (error) {
      bindings.onError(error);
    }
  };
  for (const key of Object.keys(DISPLAY_LABELS) as (keyof DisplayParams)[]) {
    gui
      .add(bindings.display, key)
      .name(DISPLAY_LABELS[key])
      .listen()
      .onChange(() => guarded(() => bindings.onDisplayChange()));
  }
  const groups = gui.addFolder('Muscle groups (on / off)');
  for (const group of Object.keys(bindings.groups)) {
    groups
      .add(bindings.groups, group)
      .name(group.replace('_', ' '))
      .listen()
      .onChange((active: boolean) => guarded(() => bindings.onGroupChange(group, active)));
  }
  groups.close();
  return gui;
}
