/**
 * One running app in a part of a page: the renderer, simulation, scene, views, UI and page
 * API wired together in `dom` (the document for the app page, a shadow root for the
 * <homunculus-sim> element), with `options` in place of the page's URL. Each call runs its own
 * simulation, so several can share a page. No logic lives here, only the wiring.
 */
import { CannonControl } from './cannon_control';
import { CycleStepper } from '../cycle/cycle_stepper';
import { loadModels } from '../models/loader';
import type { NetworkSet } from '../models/network_set';
import { ReachControl } from './reach_control';
import { SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import { Emitter, forwardBallEvents } from './events';
import { SimulationLoop } from './loop';
import { createPageApi, type PageApiHandle } from './page_api';
import { CameraFramer } from '../render/camera_framer';
import { createRenderer } from '../render/renderer';
import { RendererRecovery } from './renderer_recovery';
import { SimView } from '../render/sim_view';
import { Stage } from '../render/stage';
import { TargetMarker } from '../render/target_marker';
import { Reporter } from './reporter';
import { SCENES, SCENE_NAMES } from '../scenes/index';
import { ScenePlayer } from '../scenes/scene_player';
import { DivergenceMonitor } from '../sim/divergence_monitor';
import { Simulation } from '../sim/simulation';
import { bindControls } from '../ui/controls';
import { createGui } from '../ui/gui';
import { Hud } from '../ui/hud';
import { HelpOverlay } from '../ui/help_overlay';
import { Layout, memoryStorage, NARROW_HOST_PX, pageStorage } from '../ui/layout';
import { MuscleInfoPanel } from '../ui/muscle_info_panel';
import { MuscleLegend } from '../ui/muscle_legend';
import { PlotPanel } from '../ui/plots';
import { RetinaPanels } from '../ui/retina_panels';
import { StatusLine } from '../ui/status_line';
import { TargetDrag } from '../ui/target_drag';
import { ThrowDrag } from '../ui/throw_drag';
import { ThrowHint, throwHintText } from '../ui/throw_hint';
import { ViewDescription, viewFacts } from '../ui/view_description';
import { ViewController } from './view_controller';
import type { AppParams } from './params';

/** Below this width of the host (CSS px) the plots start hidden, leaving the view to the body. */
const PLOTS_MIN_WIDTH_PX = 900;
const MODELS_LABEL = 'Loading the controller networks';

/** Where an app is mounted: its elements by id (the app page's markup, web/index.html). */
export interface AppDom {
  /** The document or shadow root holding the markup. */
  root: Document | ShadowRoot;
  /** The element the app fills (its width decides the plots' default). */
  host: HTMLElement;
}

export interface MountOptions {
  params: AppParams;
  /** Problems met while reading the params, each shown as a warning. */
  problems: readonly string[];
  /** The models directory (absolute, or relative to the page), ending in '/'. */
  modelsUrl: string;
  /** Open another scene (the page reloads with ?scene=; the element remounts). */
  openScene(name: string): void;
  /** Start paused (default false: running). */
  autoplay?: boolean;
  /** Keep the panels' layout across reloads in localStorage (the app page; default false). */
  persistLayout?: boolean;
}

/** A mounted app: its page API, the status it reports to, and its lifetime. */
export interface MountedApp {
  pageApi: PageApiHandle;
  emitter: Emitter;
  reporter: Reporter;
  /** Resolves once the app runs (rejects when it cannot start; the status line says why). */
  started: Promise<AppLifetime>;
}

export interface AppLifetime {
  /** Stop drawing and stepping (scrolled out of view, a hidden tab); `resume` goes on. */
  suspend(): void;
  resume(): void;
  /** Free the simulation, the networks and the renderer; the app cannot run again. */
  dispose(): Promise<void>;
}

/** Mount an app in `dom` (module header). */
export function mountApp(dom: AppDom, options: MountOptions): MountedApp {
  const byId = <T extends HTMLElement>(id: string): T => {
    const element = dom.root.getElementById(id);
    if (element === null) throw new Error(`The app's markup has no #${id}`);
    return element as T;
  };
  const emitter = new Emitter();
  const statusLine = new StatusLine(byId('status'));
  const reporter = new Reporter(emitter, statusLine);
  const pageApi = createPageApi(emitter);
  const started = start(dom, options, byId, emitter, statusLine, reporter, pageApi);
  started.catch((error: unknown) => {
    reporter.progress(null);
    reporter.error(error);
    pageApi.fail(error instanceof Error ? error : new Error(String(error)));
  });
  return { pageApi, emitter, reporter, started };
}

async function start(
  dom: AppDom,
  options: MountOptions,
  byId: <T extends HTMLElement>(id: string) => T,
  emitter: Emitter,
  statusLine: StatusLine,
  reporter: Reporter,
  pageApi: PageApiHandle,
): Promise<AppLifetime> {
  reporter.progress('Loading physics…');
  const { params, problems } = options;
  problems.forEach((problem) => reporter.warn(problem));

  // The networks download beside the physics; the page runs without them meanwhile.
  statusLine.setProgress(MODELS_LABEL, 0);
  const networks: Promise<NetworkSet> = loadModels(options.modelsUrl, {
    onProgress: (p) => statusLine.setProgress(MODELS_LABEL, p.overall),
  });
  networks.catch(() => {}); // handled below, once the page is wired

  const canvas = byId<HTMLCanvasElement>('view');
  const layout = new Layout((options.persistLayout ? pageStorage() : null) ?? memoryStorage(), dom.host.clientWidth < NARROW_HOST_PX);
  layout.bindPanels(dom.root, () => {});
  const created = await Promise.all([
    createRenderer(canvas, params.renderer),
    Simulation.load(),
  ]);
  const [{ renderer, backend, notice }, sim] = created;
  if (notice) reporter.warn(notice);
  sim.setEyeMotion(params.eye);

  const stage = new Stage(renderer, canvas);
  const sceneInfo = SCENES[params.scene]({ scene: stage.scene, sim });
  reporter.caption(sceneInfo.caption ?? null);
  // The cycle steps through the scene player, so the scene's timeline keeps its times.
  // The cannon's auto-fire sits in front of the player, so shots fall on exact simulated times.
  const cycle = new SensorimotorCycle(sim, null, { stepper: { step: (n) => cannon.step(n) } });
  const reach = new ReachControl(sim, (message) => reporter.warn(message), cycle);
  reach.setDnnAvailability('the controller networks are still loading');
  if (sceneInfo.control) reach.preset(sceneInfo.control);
  const player = new ScenePlayer(sim, sceneInfo.script ?? null, () => reach.apply());
  const cannon = new CannonControl(sim, player, (message) => reporter.warn(message));
  if (sceneInfo.cannon?.speed !== undefined) cannon.params.speed = sceneInfo.cannon.speed;
  if (sceneInfo.cannon?.autoFire) cannon.setAutoFire(true, sceneInfo.cannon.interval);
  cannon.params.throwMode = sceneInfo.throwByDrag ?? false;
  const drainEvents = () => void forwardBallEvents(sim, emitter);
  // A failed DNN tick (a session that throws, a network's non-finite output): the page names
  // it and the oracle takes over; 'dnn' stays refused until a reload, with the reason.
  const stepper = new CycleStepper(cannon, cycle, (error) => {
    const message = error instanceof Error ? error.message : String(error);
    if (reach.controller !== 'dnn') {
      reporter.error(error);
      return;
    }
    console.warn(error); // the stack, for developers
    reporter.warn(`The DNN controller stopped: ${message}. The oracle runs instead.`);
    reach.setDnnAvailability(`a control tick failed (${message}); reload the page to try the networks again`);
  });
  const simView = new SimView(sim);
  cannon.onFire = () => simView.vision.cannon.fired();
  const targetMarker = new TargetMarker(reach);
  stage.scene.add(simView.root, targetMarker.root);
  const targetDrag = new TargetDrag(canvas, stage, reach);
  const onError = (error: unknown) => reporter.error(error);
  // Framed with the human: the reach target, and in a scene that fires the cannon its barrel
  // (the carriage may leave the view, so the human stays large).
  const barrel = simView.vision.cannon.root.getObjectByName('cannon-barrel');
  const framedExtras = sceneInfo.cannon && barrel ? [barrel, targetMarker.root] : [targetMarker.root];
  const framer = new CameraFramer({ stage, canvas, area: byId('stage-area'), human: simView.body.root, extras: () => framedExtras });
  framer.setSceneView(sceneInfo.view ?? { position: stage.camera.position.toArray(), target: stage.controls.target.toArray() }, sceneInfo.view?.portrait);
  const touch = globalThis.matchMedia?.('(pointer: coarse)').matches === true;
  const hint = new ThrowHint(byId('hint'), layout, throwHintText(cannon.params.throwMode, touch), () => {});
  const throwDrag = new ThrowDrag(
    canvas,
    stage,
    () => cannon.params.throwMode,
    (thrown) => {
      cannon.throwBall(thrown);
      hint.dismiss();
    },
    onError,
  );
  stage.scene.add(throwDrag.preview);
  const help = new HelpOverlay(byId('help'), byId('help-close'), byId('help-button'), canvas);
  const description = new ViewDescription(byId('view-description'));

  const loop = new SimulationLoop(stepper);
  loop.timeScale = params.speed;
  const plots = new PlotPanel(byId('plots'), sim);
  plots.shown = params.panels?.plots ?? dom.host.clientWidth >= PLOTS_MIN_WIDTH_PX;
  const divergence = new DivergenceMonitor(sim, (message) => reporter.warn(message));
  const muscleLegend = new MuscleLegend(sim.muscleGroupNames());
  byId('legend-slot').append(muscleLegend.element);
  const view = new ViewController({
    sim,
    stage,
    simView,
    panels: new RetinaPanels(byId('retina-panels'), sim),
    muscleCard: new MuscleInfoPanel(byId('muscle-info'), () => view.select(null)),
    muscleLegend,
    phase: () => player.phase(),
    caption: (text) => reporter.caption(text),
    beforeSync: () => divergence.check(),
  });
  if (sceneInfo.display) view.setDisplay(sceneInfo.display);
  if (params.panels !== null) view.setDisplay({ retinaPanels: params.panels.retina });
  if (params.skin) view.setDisplay({ skin: true });

  const pauseButton = byId<HTMLButtonElement>('pause');
  const hud = new Hud({ time: byId('sim-time'), fps: byId('fps'), renderer: byId('renderer-label'), resets: byId('resets'), pauseButton });
  hud.setRenderer(backend);
  const commands = {
    togglePause: () => loop.togglePause(),
    stepOnce: () => {
      loop.pause();
      loop.step(1);
    },
    reset: () => loop.reset(),
    frameHuman: () => framer.frameNow(),
  };
  byId('frame').addEventListener('click', () => commands.frameHuman());
  bindControls(
    { canvas, pauseButton, stepButton: byId('step'), resetButton: byId('reset') },
    {
      ...commands,
      toggleMuscles: () => view.toggle('muscles'),
      toggleRays: () => view.toggle('photoreceptorRays'),
      togglePlots: () => (plots.shown = !plots.shown),
      toggleHelp: () => help.toggle(),
      pick: (x, y) => view.pickAt(x, y),
      onError,
    },
  );
  const gui = createGui(byId('gui'), {
    scene: {
      name: params.scene,
      names: SCENE_NAMES,
      open: (name) => options.openScene(name),
    },
    commands,
    control: reach.params,
    onControllerChange: (name) => reach.trySetController(name),
    onLimbChange: (limb) => reach.setLimb(limb),
    onOracleFollowsChange: (follows) => reach.setOracleFollows(follows),
    onShowTargetChange: (show) => reach.setShowTarget(show),
    display: view.display,
    groups: view.groups,
    onDisplayChange: () => view.applyDisplay(),
    onGroupChange: (group, active) => view.setGroupActive(group, active),
    cannon: {
      params: cannon.params,
      fire: () => cannon.fireFromParams(),
      aimAtHuman: () => void cannon.aimAtHuman(),
      onAutoFireChange: (enabled, interval) => cannon.setAutoFire(enabled, interval),
    },
    clock: loop,
    plots,
    onError,
  });
  if (!layout.guiOpen) gui.close();
  gui.onOpenClose((changed) => {
    if (changed === gui) layout.setGuiOpen(!(gui as unknown as { _closed: boolean })._closed);
  });

  let disposed = false;
  const frame = (nowMs: number): void => {
    try {
      loop.tick(nowMs);
      drainEvents();
      view.redraw();
      framer.update(); // after the body's sync: the next frame draws the new view
      plots.sample();
      hud.update(nowMs, sim.time, loop.isPaused, sim.warnings);
      description.update(nowMs, () => viewFacts(sim, { scene: params.scene, controller: reach.controller, paused: loop.isPaused, phase: player.phase()?.caption ?? null }));
    } catch (error) {
      // A bug, not bad input: stop rather than repeat the error every frame.
      view3d.stop();
      loop.pause();
      reporter.error(error);
    }
  };

  const models = { state: 'loading' as 'loading' | 'ready' | 'failed', error: null as string | null, config: null as string | null };
  const modelsSettled = networks.then(
    (set) => {
      cycle.setNetworks(set);
      reach.setDnnAvailability(null);
      Object.assign(models, { state: 'ready', config: typeof set.manifest.config === 'string' ? set.manifest.config : null });
    },
    (error: unknown) => {
      const message = error instanceof Error ? error.message : String(error);
      reach.setDnnAvailability(`the controller networks failed to load (${message})`);
      Object.assign(models, { state: 'failed', error: message });
      reporter.warn(`The DNN controller is unavailable — ${message}. The oracle and 'none' controllers still work.`);
    },
  );
  modelsSettled.finally(() => statusLine.setProgress(null));
  // The controller asked for (a URL parameter, an attribute): the DNN once its networks are in.
  const wanted = params.controller;
  if (wanted !== null) {
    const choose = () => {
      if (!disposed && !reach.trySetController(wanted)) reporter.warn(`The controller '${wanted}' could not be started; keeping '${reach.controller}'.`);
    };
    if (wanted === 'dnn') void modelsSettled.then(choose);
    else choose();
  }

  // A lost device (a GPU reset): a new renderer on the same canvas; the simulation goes on.
  const view3d = new RendererRecovery(renderer, {
    canvas,
    backend,
    frame,
    stepOnly: (nowMs) => {
      loop.tick(nowMs);
      drainEvents();
      view.sync();
      hud.update(nowMs, sim.time, loop.isPaused, sim.warnings);
    },
    adopt: (next) => stage.setRenderer(next),
    warn: (message) => reporter.warn(message),
    error: (error) => reporter.error(error),
  });

  reporter.progress(null);
  pageApi.attach({
    sim,
    loop,
    backend,
    warnings: reporter.warnings,
    scene: params.scene,
    phase: () => player.phase(),
    view,
    reach,
    models: () => ({ ...models }),
    stepExactly: (n) => stepper.stepExactly(n),
    targetOnCanvas: () => targetDrag.markerOnCanvas(),
    redraw: () => view.sync(true), // the next animation frame draws it
    setView: (position, target) => {
      framer.release();
      stage.setView(position, target);
    },
    humanOnCanvas: () => framer.humanOnCanvas(),
    frameHuman: () => {
      framer.frameNow();
      framer.update();
    },
    simulateDeviceLoss: () => view3d.loseDevice(),
    cannon,
    drainEvents,
  }, modelsSettled);
  const resume = () => {
    if (!disposed) view3d.start();
  };
  const suspend = () => view3d.stop();
  if (options.autoplay === false) loop.pause();
  resume();
  return {
    suspend,
    resume,
    dispose: async () => {
      if (disposed) return;
      disposed = true;
      loop.pause();
      framer.dispose();
      stage.dispose();
      view3d.dispose();
      await networks.then((set) => set.release(), () => {});
      sim.free();
    },
  };
}
