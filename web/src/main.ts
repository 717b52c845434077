/**
 * Entry point: wires the renderer, simulation, scene, views, UI and page API together,
 * then hands the frame function to `renderer.setAnimationLoop`. No logic lives here.
 */
import './ui/style.css';
import { CannonControl } from './app/cannon_control';
import { CycleStepper } from './cycle/cycle_stepper';
import { loadModels } from './models/loader';
import type { NetworkSet } from './models/network_set';
import { ReachControl } from './app/reach_control';
import { SensorimotorCycle } from './cycle/sensorimotor_cycle';
import { Emitter, forwardBallEvents } from './app/events';
import { SimulationLoop } from './app/loop';
import { createPageApi } from './app/page_api';
import { parseParams } from './app/params';
import { createRenderer } from './render/renderer';
import { SimView } from './render/sim_view';
import { Stage } from './render/stage';
import { TargetMarker } from './render/target_marker';
import { Reporter } from './app/reporter';
import { SCENES, SCENE_NAMES } from './scenes/index';
import { ScenePlayer } from './scenes/scene_player';
import { DivergenceMonitor } from './sim/divergence_monitor';
import { Simulation } from './sim/simulation';
import { bindControls } from './ui/controls';
import { createGui } from './ui/gui';
import { Hud } from './ui/hud';
import { MuscleInfoPanel } from './ui/muscle_info_panel';
import { PlotPanel } from './ui/plots';
import { RetinaPanels } from './ui/retina_panels';
import { StatusLine } from './ui/status_line';
import { TargetDrag } from './ui/target_drag';
import { ThrowDrag } from './ui/throw_drag';
import { ViewController } from './app/view_controller';

const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

/** Where the controller networks are, relative to the page (public/models/ in the source). */
const MODELS_URL = 'models/';
const MODELS_LABEL = 'Loading the controller networks';
/** Below this page width (CSS px) the plots start hidden, leaving the view to the body. */
const PLOTS_MIN_WIDTH_PX = 900;

const emitter = new Emitter();
const statusLine = new StatusLine(byId('status'));
const reporter = new Reporter(emitter, statusLine);
const pageApi = createPageApi(emitter);
window.homunculus = pageApi.api;
window.addEventListener('error', (event) => reporter.error(event.error ?? event.message));
window.addEventListener('unhandledrejection', (event) => reporter.error(event.reason));

async function start(): Promise<void> {
  reporter.progress('Loading physics…');
  const { params, problems } = parseParams(location.search, SCENE_NAMES);
  problems.forEach((problem) => reporter.warn(problem));

  // The networks download beside the physics; the page runs without them meanwhile.
  statusLine.setProgress(MODELS_LABEL, 0);
  const networks: Promise<NetworkSet> = loadModels(MODELS_URL, {
    onProgress: (p) => statusLine.setProgress(MODELS_LABEL, p.overall),
  });
  networks.catch(() => {}); // handled below, once the page is wired

  const canvas = byId<HTMLCanvasElement>('view');
  const [{ renderer, backend, notice }, sim] = await Promise.all([
    createRenderer(canvas, params.renderer),
    Simulation.load(),
  ]);
  if (notice) reporter.warn(notice);

  const stage = new Stage(renderer, canvas);
  const sceneInfo = SCENES[params.scene]({ scene: stage.scene, sim });
  reporter.caption(sceneInfo.caption ?? null);
  if (sceneInfo.view) stage.setView(sceneInfo.view.position, sceneInfo.view.target);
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
  const drainEvents = () => void forwardBallEvents(sim, emitter);
  const stepper = new CycleStepper(cannon, cycle, (error) => {
    reporter.error(error);
    reach.setDnnAvailability(`a control tick failed (${error instanceof Error ? error.message : String(error)})`);
  });
  const simView = new SimView(sim);
  stage.scene.add(simView.root, new TargetMarker(reach).root);
  const targetDrag = new TargetDrag(canvas, stage, reach);
  const onError = (error: unknown) => reporter.error(error);
  const throwDrag = new ThrowDrag(canvas, stage, () => cannon.params.throwMode, (thrown) => cannon.throwBall(thrown), onError);
  stage.scene.add(throwDrag.preview);

  const loop = new SimulationLoop(stepper);
  loop.timeScale = params.speed;
  const plots = new PlotPanel(byId('plots'), sim);
  plots.shown = window.innerWidth >= PLOTS_MIN_WIDTH_PX;
  const divergence = new DivergenceMonitor(sim, (message) => reporter.warn(message));
  const view = new ViewController({
    sim,
    stage,
    simView,
    panels: new RetinaPanels(byId('retina-panels'), sim),
    muscleCard: new MuscleInfoPanel(byId('muscle-info'), () => view.select(null)),
    phase: () => player.phase(),
    caption: (text) => reporter.caption(text),
    beforeSync: () => divergence.check(),
  });
  if (sceneInfo.display) view.setDisplay(sceneInfo.display);

  const pauseButton = byId<HTMLButtonElement>('pause');
  const hud = new Hud({ time: byId('sim-time'), fps: byId('fps'), renderer: byId('renderer-label'), pauseButton });
  hud.setRenderer(backend);
  const commands = {
    togglePause: () => loop.togglePause(),
    stepOnce: () => {
      loop.pause();
      loop.step(1);
    },
    reset: () => loop.reset(),
  };
  bindControls(
    { canvas, pauseButton, stepButton: byId('step'), resetButton: byId('reset') },
    {
      ...commands,
      toggleMuscles: () => view.toggle('muscles'),
      toggleRays: () => view.toggle('photoreceptorRays'),
      togglePlots: () => (plots.shown = !plots.shown),
      pick: (x, y) => view.pickAt(x, y),
      onError,
    },
  );
  createGui(byId('gui'), {
    scene: {
      name: params.scene,
      names: SCENE_NAMES,
      open: (name) => {
        const url = new URL(window.location.href);
        url.searchParams.set('scene', name);
        window.location.assign(url);
      },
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

  const frame = (nowMs: number): void => {
    try {
      loop.tick(nowMs);
      drainEvents();
      view.redraw();
      plots.sample();
      hud.update(nowMs, sim.time, loop.isPaused);
    } catch (error) {
      // A bug, not bad input: stop rather than repeat the error every frame.
      renderer.setAnimationLoop(null);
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
    setView: (position, target) => stage.setView(position, target),
    cannon,
    drainEvents,
  }, modelsSettled);
  renderer.setAnimationLoop(frame);
}

start().catch((error: unknown) => {
  reporter.progress(null);
  reporter.error(error);
  pageApi.fail(error instanceof Error ? error : new Error(String(error)));
});
