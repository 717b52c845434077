/**
 * The stage: three.js scene, lights, camera and orbit controls, sized to the canvas.
 * Units: metres; world frame +Y up, the human faces +Z (same as the simulation).
 */
import * as THREE from 'three/webgpu';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** Camera start: in front of and to the right of the seated human, looking at the chest. */
const CAMERA_POSITION = new THREE.Vector3(1.5, 1.15, 2.3);
const CAMERA_TARGET = new THREE.Vector3(0, 0.62, 0.15);

export class Stage {
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
  readonly controls: OrbitControls;
  private readonly resizeObserver: ResizeObserver;

  constructor(
    private renderer: THREE.WebGPURenderer,
    private readonly canvas: HTMLCanvasElement,
  ) {
    this.scene.background = new THREE.Color(0xdfe6ee);
    this.scene.fog = new THREE.Fog(0xdfe6ee, 8, 20);
    this.addLights();

    this.camera.position.copy(CAMERA_POSITION);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.copy(CAMERA_TARGET);
    this.controls.enableDamping = true;
    this.controls.minDistance = 0.5;
    this.controls.maxDistance = 10;
    this.controls.maxPolarAngle = Math.PI * 0.495; // stay above the floor
    this.controls.update();

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(canvas);
    this.resize();
  }

  /** Draw one frame. */
  render(): void {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  /** Draw with `renderer` from now on (a new one after a lost device), sized to the canvas. */
  setRenderer(renderer: THREE.WebGPURenderer): void {
    this.renderer = renderer;
    this.resize();
  }

  /** Put the camera at `position` looking at `target` (world, m). */
  setView(position: readonly number[], target: readonly number[]): void {
    this.camera.position.set(position[0], position[1], position[2]);
    this.controls.target.set(target[0], target[1], target[2]);
    this.controls.update();
  }

  /** The canvas's CSS size, px (picking and projection work in these units). */
  canvasSize(): { width: number; height: number } {
    return { width: Math.max(1, this.canvas.clientWidth), height: Math.max(1, this.canvas.clientHeight) };
  }

  /** Match the drawing buffer and camera aspect to the canvas's CSS size. */
  resize(): void {
    const width = Math.max(1, this.canvas.clientWidth);
    const height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.controls.dispose();
  }

  private addLights(): void {
    this.scene.add(new THREE.HemisphereLight(0xf4f7ff, 0x8a7f70, 1.6));

    // Key light from above-front-right; its shadow box covers the stool and the arms' reach.
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(1.5, 4, 2.5);
    sun.target.position.set(0, 0.6, 0);
    sun.castShadow = true;
    sun.shadow.mapSize.set(1024, 1024);
    const box = sun.shadow.camera;
    box.left = -1.5;
    box.right = 1.5;
    box.top = 1.5;
    box.bottom = -1.5;
    box.near = 0.5;
    box.far = 10;
    sun.shadow.bias = -0.0005;
    sun.shadow.normalBias = 0.02;
    this.scene.add(sun, sun.target);
  }
}
