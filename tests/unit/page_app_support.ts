/**
 * The page API (web/src/app/page_api.ts) over the real wasm simulation in Node, wired as
 * app/mount.ts wires it — the reach control, the cannon and its auto-fire, the loop, the view
 * controller with the real SimView — with only what draws faked: the stage (a camera, no
 * renderer), the retina panels and the muscle card.
 */
import { readFileSync } from 'node:fs';
import * as THREE from 'three/webgpu';
import { CannonControl } from '../../web/src/app/cannon_control';
import { Emitter, forwardBallEvents } from '../../web/src/app/events';
import { SimulationLoop } from '../../web/src/app/loop';
import { createPageApi, type HomunculusApi } from '../../web/src/app/page_api';
import { ReachControl } from '../../web/src/app/reach_control';
import { ViewController, type ViewParts } from '../../web/src/app/view_controller';
import { SimView } from '../../web/src/render/sim_view';
import { Simulation } from '../../web/src/sim/simulation';

export const WASM_BYTES = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));

export interface TestApp {
  api: HomunculusApi;
  sim: Simulation;
  /** The status line's warnings (the page API's state().warnings). */
  warnings: string[];
  /** Everything a refused call must leave as it was: state() and the sim's own state. */
  snapshot(): unknown;
  free(): void;
}

/** A page API on a fresh simulation, attached and ready. */
export async function createTestApp(): Promise<TestApp> {
  const sim = await Simulation.load(WASM_BYTES);
  const emitter = new Emitter();
  const warnings: string[] = [];
  emitter.on('warning', (message) => warnings.push(String(message)));
  const reach = new ReachControl(sim, (message) => warnings.push(message));
  const cannon = new CannonControl(sim, sim, (message) => warnings.push(message));
  const loop = new SimulationLoop(cannon);
  const camera = new THREE.PerspectiveCamera(45, 4 / 3, 0.05, 50);
  camera.position.set(1.5, 1.3, 2.5);
  camera.lookAt(0, 0.9, 0);
  const simView = new SimView(sim);
  const parts = {
    sim,
    stage: { camera, canvasSize: () => ({ width: 800, height: 600 }), render: () => {} },
    simView,
    panels: { visible: true, sync: () => {} },
    muscleCard: { show: () => {} },
    phase: () => null,
    caption: () => {},
  } as unknown as ViewParts;
  const view = new ViewController(parts);
  const { api, attach } = createPageApi(emitter);
  attach({
    sim,
    loop,
    backend: 'webgl2',
    warnings,
    scene: 'cannon',
    phase: () => null,
    view,
    reach,
    targetOnCanvas: () => null,
    redraw: () => view.sync(true),
    setView: () => {},
    cannon,
    drainEvents: () => void forwardBallEvents(sim, emitter),
  });
  await api.ready;
  const snapshot = () => ({
    state: api.state(),
    digest: sim.stateDigest(),
    headTarget: sim.headTarget(),
    controller: sim.controller,
    ballColor: sim.ballColor(),
    activations: Array.from(sim.activations()),
    cannonParams: { ...cannon.params },
    reachParams: { ...reach.params },
  });
  return {
    api,
    sim,
    warnings,
    snapshot,
    free: () => {
      simView.dispose();
      sim.free();
    },
  };
}
