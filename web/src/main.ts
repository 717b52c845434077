/**
 * Entry point: wires the renderer, simulation, scene, UI and page API together,
 * then hands the frame function to `renderer.setAnimationLoop`. No logic lives here.
 */
import './ui/style.css';
import { Emitter } from './events';
import { SimulationLoop } from './loop';
import { createPageApi } from './page_api';
import { parseParams } from './params';
import { BodyView } from './render/body_view';
import { createRenderer } from './render/renderer';
import { Stage } from './render/stage';
import { Reporter } from './reporter';
import { SCENES, SCENE_NAMES } from './scenes/index';
import { DivergenceMonitor } from './sim/divergence_monitor';
import { Simulation } from './sim/simulation';
import { bindControls } from './ui/controls';
import { Hud } from './ui/hud';
import { StatusLine } from './ui/status_line';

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
  const bodyView = new BodyView(sim);
  stage.scene.add(bodyView.root);

  const loop = new SimulationLoop(sim);
  const divergence = new DivergenceMonitor(sim, (message) => reporter.warn(message));
  const pauseButton = byId<HTMLButtonElement>('pause');
  const hud = new Hud({ time: byId('sim-time'), fps: byId('fps'), renderer: byId('renderer-label'), pauseButton });
  hud.setRenderer(backend);

  const redraw = (): void => {
    divergence.check();
    bodyView.sync(sim);
    stage.render();
  };
  bindControls(
    { canvas, pauseButton, stepButton: byId('step'), resetButton: byId('reset') },
    {
      togglePause: () => loop.togglePause(),
      stepOnce: () => {
        loop.pause();
        loop.step(1);
      },
      reset: () => loop.reset(),
      onError: (error) => reporter.error(error),
    },
  );

  const frame = (nowMs: number): void => {
    try {
      loop.tick(nowMs);
      redraw();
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
    redraw,
    setView: (position, target) => stage.setView(position, target),
  });
  renderer.setAnimationLoop(frame);
}

start().catch((error: unknown) => {
  reporter.progress(null);
  reporter.error(error);
  pageApi.fail(error instanceof Error ? error : new Error(String(error)));
});
