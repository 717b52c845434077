/**
 * The settings panel (lil-gui), bound to the params objects of ViewController and
 * ReachControl: the scene (choosing one reloads the page with ?scene=), pause / step / reset
 * (as the toolbar), the controller (dnn / oracle / none; dnn is refused, with the reason in the
 * status line, until the networks have loaded or when they failed to), what the oracle
 * follows (the target or the ball), the limb
 * that reaches for the target and a "show target" toggle; display toggles (muscles, skin,
 * photoreceptor rays, gaze lines, retina panels) and a checkbox per muscle group (on /
 * deactivated); a Cannon folder (thesis 5.3.2: yaw and pitch in degrees, speed, fire, auto-fire
 * every so many SIMULATED seconds, "aim at the human", "throw by dragging"); the time scale
 * (simulated s per wall s) and the live plots toggle. Controllers `listen()`, so changes made by keys, the page API or a scene's
 * timeline show up here too.
 */
import GUI from 'lil-gui';
import { cannonLimits, type CannonParams } from '../app/cannon_control';
import { CONTROLLER_CHOICES } from '../app/controller_choice';
import { ORACLE_FOLLOWS, TARGET_LIMBS, type ControlParams, type OracleFollows, type TargetLimb } from '../app/reach_control';
import type { DisplayParams } from '../app/display';
import { TIME_SCALE_LIMITS } from '../app/loop';

export interface GuiBindings {
  /** The scene now and how to open another (the page reloads with ?scene=). */
  scene: { name: string; names: readonly string[]; open(name: string): void };
  /** The toolbar's commands, also in the panel. */
  commands: { togglePause(): void; stepOnce(): void; reset(): void };
  control: ControlParams;
  /** A new controller choice (a refused one is shown in the status line and the field reverts). */
  onControllerChange(name: string): void;
  onLimbChange(limb: TargetLimb): void;
  onOracleFollowsChange(follows: OracleFollows): void;
  onShowTargetChange(show: boolean): void;
  display: DisplayParams;
  groups: Record<string, boolean>;
  onDisplayChange(): void;
  onGroupChange(group: string, active: boolean): void;
  /** The cannon's params (angles in degrees) and its actions; none: no Cannon folder. */
  cannon?: {
    params: CannonParams;
    fire(): void;
    aimAtHuman(): void;
    onAutoFireChange(enabled: boolean, interval: number): void;
  };
  /** The loop's time scale (SimulationLoop: simulated s per wall s, in TIME_SCALE_LIMITS). */
  clock: { timeScale: number };
  /** The live plots panel (PlotPanel). */
  plots: { shown: boolean };
  onError(error: unknown): void;
}

const DEG = 180 / Math.PI;

/** Dropdown labels of the controllers. */
const CONTROLLER_LABELS: Record<(typeof CONTROLLER_CHOICES)[number], string> = {
  dnn: 'dnn (networks)',
  oracle: 'oracle',
  none: 'none',
};

const DISPLAY_LABELS: Record<keyof DisplayParams, string> = {
  muscles: 'muscles (m)',
  skin: 'skin',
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
  const scene = { scene: bindings.scene.name };
  gui.add(scene, 'scene', [...bindings.scene.names]).name('scene').onChange((name: string) => guarded(() => bindings.scene.open(name)));
  const commands = {
    'pause / resume (space)': () => guarded(() => bindings.commands.togglePause()),
    'step (→)': () => guarded(() => bindings.commands.stepOnce()),
    'reset (r)': () => guarded(() => bindings.commands.reset()),
  };
  for (const name of Object.keys(commands) as (keyof typeof commands)[]) gui.add(commands, name);
  gui.add(bindings.clock, 'timeScale', TIME_SCALE_LIMITS[0], TIME_SCALE_LIMITS[1], 0.05).name('time scale (×)').decimals(2).listen();
  gui.add(bindings.plots, 'shown').name('plots (p)').listen();
  const control = gui.addFolder('Control');
  const controllerOptions = Object.fromEntries(CONTROLLER_CHOICES.map((name) => [CONTROLLER_LABELS[name], name]));
  control
    .add(bindings.control, 'controller', controllerOptions)
    .name('controller')
    .listen()
    .onChange((name: string) => guarded(() => bindings.onControllerChange(name)));
  control
    .add(bindings.control, 'oracleFollows', [...ORACLE_FOLLOWS])
    .name('oracle follows')
    .listen()
    .onChange((follows: OracleFollows) => guarded(() => bindings.onOracleFollowsChange(follows)));
  control
    .add(bindings.control, 'limb', [...TARGET_LIMBS])
    .name('reaching limb')
    .listen()
    .onChange((limb: TargetLimb) => guarded(() => bindings.onLimbChange(limb)));
  control
    .add(bindings.control, 'showTarget')
    .name('show target')
    .listen()
    .onChange((show: boolean) => guarded(() => bindings.onShowTargetChange(show)));
  for (const key of Object.keys(DISPLAY_LABELS) as (keyof DisplayParams)[]) {
    gui
      .add(bindings.display, key)
      .name(DISPLAY_LABELS[key])
      .listen()
      .onChange(() => guarded(() => bindings.onDisplayChange()));
  }
  if (bindings.cannon) addCannonFolder(gui, bindings.cannon, guarded);
  const groups = gui.addFolder('Muscle groups (on / off)');
  for (const group of Object.keys(bindings.groups)) {
    groups
      .add(bindings.groups, group)
      .name(group.replace('_', ' '))
      .listen()
      .onChange((active: boolean) => guarded(() => bindings.onGroupChange(group, active)));
  }
  groups.close();
  labelControls(gui);
  return gui;
}

/**
 * lil-gui shows each controller's name beside its input but does not tie them together, so
 * a screen reader announces a bare checkbox: give each unnamed input, select and button the
 * name of its controller.
 */
function labelControls(gui: GUI): void {
  for (const controller of gui.controllersRecursive()) {
    const name = controller.$name.textContent?.trim() ?? '';
    for (const element of controller.domElement.querySelectorAll<HTMLElement>('input, select, button')) {
      const named = element.hasAttribute('aria-label') || (element.tagName === 'BUTTON' && element.textContent?.trim()); // a select's options do not name it
      if (!named) element.setAttribute('aria-label', name);
    }
  }
}

function addCannonFolder(gui: GUI, cannon: NonNullable<GuiBindings['cannon']>, guarded: (action: () => void) => void): void {
  const folder = gui.addFolder('Cannon');
  const p = cannon.params;
  const limits = cannonLimits();
  folder.add(p, 'yawDeg', limits.yaw[0] * DEG, limits.yaw[1] * DEG, 0.5).name('yaw (°)').decimals(1).listen();
  folder.add(p, 'pitchDeg', limits.pitch[0] * DEG, limits.pitch[1] * DEG, 0.5).name('pitch (°)').decimals(1).listen();
  folder.add(p, 'speed', limits.speed[0], limits.speed[1], 0.5).name('speed (m/s)').decimals(1).listen();
  const actions = { fire: () => guarded(() => cannon.fire()), aimAtHuman: () => guarded(() => cannon.aimAtHuman()) };
  folder.add(actions, 'fire').name('fire');
  folder.add(actions, 'aimAtHuman').name('aim at the human');
  const autoFire = () => guarded(() => cannon.onAutoFireChange(p.autoFire, p.interval));
  folder.add(p, 'autoFire').name('auto-fire').listen().onChange(autoFire);
  folder.add(p, 'interval', limits.interval[0], 10, 0.1).name('every (s, simulated)').listen().onFinishChange(autoFire);
  folder.add(p, 'autoAim').name('auto-fire aims at human').listen();
  folder.add(p, 'throwMode').name('throw by dragging (or Shift-drag)').listen();
}
