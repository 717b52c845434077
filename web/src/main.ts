/**
 * Entry point: wires the renderer, simulation, scene, views, UI and page API together,
 * then hands the frame function to `renderer.setAnimationLoop`. No logic lives here.
 */
import './ui/style.css';
import { ReachControl } from './control/reach_control';
import { Emitter } from './events';
import { SimulationLoop } from './loop';
import { createPageApi } from './page_api';
import { parseParams } from './params';
import { createRenderer } from './render/renderer';
import { SimView } from './render/sim_view';
import { Stage } from './render/stage';
import { TargetMarker } from './render/target_marker';
import { Reporter } from './reporter';
import { SCENES, SCENE_NAMES } from './scenes/index';
import { ScenePlayer } from './scenes/scene_player';
import { DivergenceMonitor } from './sim/divergence_monitor';
import { Simulation } from './sim/simulation';
import { bindControls } from './ui/controls';
import { createGui } from './ui/gui';
import { Hud } from './ui/hud';
import { MuscleInfoPanel } from './ui/muscle_info_panel';
import { RetinaPanels } from './ui/retina_panels';
import { StatusLine } from './ui/status_line';
import { TargetDrag } from './ui/target_drag';
import { ViewController } from './view_controller';

const byId = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

const emitter = new Emitter();
const reporter = new Reporter(emitter, new StatusLine(byId('status')));
const pageApi = createPageApi(emitter);
window.homunculus = pageApi.api;
window.addEventListener('error', (event) => reporter.error(event.error ?? event.message));
window.addEventListener('unhandledrejection', (event) => reporter.error(event.reason));

async function start(): Promise<void> {
  reporter.progress('Loading physics…');
  const { params, problems } = parseParams(location.search, SCENE_NAMES);
  problems.forEach((problem) => reporter.warn(problem));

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
  const reach = new ReachControl(sim, (message) => reporter.warn(message));
  if (sceneInfo.control) reach.preset(sceneInfo.control);
  const player = new ScenePlayer(sim, sceneInfo.script ?? null, () => reach.apply());
  const simView = new SimView(sim);
  stage.scene.add(simView.root, new TargetMarker(reach).root);
  const targetDrag = new TargetDrag(canvas, stage, reach);

  const loop = new SimulationLoop(player);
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
  const onError = (error: unknown) => reporter.error(error);
  bindControls(
    { canvas, pauseButton, stepButton: byId('step'), resetButton: byId('reset') },
    {
      togglePause: () => loop.togglePause(),
      stepOnce: () => {
        loop.pause();
        loop.step(1);
      },
      reset: () => loop.reset(),
      toggleMuscles: () => view.toggle('muscles'),
      toggleRays: () => view.toggle('photoreceptorRays'),
      pick: (x, y) => view.pickAt(x, y),
      onError,
    },
  );
  createGui(byId('gui'), {
    control: reach.params,
    onControllerChange: (name) => reach.trySetController(name),
    onLimbChange: (limb) => reach.setLimb(limb),
    onShowTargetChange: (show) => reach.setShowTarget(show),
    display: view.display,
    groups: view.groups,
    onDisplayChange: () => view.applyDisplay(),
    onGroupChange: (group, active) => view.setGroupActive(group, active),
    onError,
  });

  const frame = (nowMs: number): void => {
    try {
      loop.tick(nowMs);
      view.redraw();
      hud.update(nowMs, sim.time, loop.isPaused);
    } catch (error) {
      // A bug, not bad input: stop rather than repeat the error every frame.
      renderer.setAnimationLoop(null);
      loop.pause();
      reporter.error(error);
    }
  };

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
    targetOnCanvas: () => targetDrag.markerOnCanvas(),
    redraw: () => view.redraw(true),
    setView: (position, target) => stage.setView(position, target),
  });
  renderer.setAnimationLoop(frame);
}

start().catch((error: unknown) => {
  reporter.progress(null);
  reporter.error(error);
  pageApi.fail(error instanceof Error ? error : new Error(String(error)));
});
