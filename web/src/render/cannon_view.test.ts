import * as THREE from 'three/webgpu';
import { describe, expect, it } from 'vitest';
import { CannonView, FLASH_MS, RECOIL_KICK_MS, RECOIL_M, RECOIL_MS, barrelProfile, cannonFrame, flashStrength, recoilOffset } from './cannon_view';

/** The sim's cannon (sim-wasm/src/world/cannon.rs): base (0, 0, 3.5), pivot 0.7 m up, barrel 0.25 m back, 0.45 m front, radius 0.12. */
function cannonShapes(yaw: number, pitch: number): Float64Array {
  const d = [Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), -Math.cos(yaw) * Math.cos(pitch)];
  const pivot = [0, 0.7, 3.5];
  const at = (k: number) => pivot.map((p, c) => p + k * d[c]);
  return Float64Array.from([
    ...[-0.3, 0.06, 3.5, 0.3, 0.06, 3.5, 0.06],
    ...[0, 0.06, 3.2, 0, 0.06, 3.8, 0.06],
    ...[0, 0.06, 3.5, 0, 0.64, 3.5, 0.07],
    ...at(-0.25), ...at(0.45), 0.12,
  ]);
}

class FakeCannonSim {
  cannonPresent = true;
  yaw = 0;
  pitch = 0;
  cannonShapes() {
    return cannonShapes(this.yaw, this.pitch);
  }
}

describe('recoilOffset', () => {
  it('is 0 before a shot, kicks out to RECOIL_M fast, eases home by RECOIL_MS', () => {
    expect(recoilOffset(NaN)).toBe(0);
    expect(recoilOffset(-5)).toBe(0);
    expect(recoilOffset(0)).toBe(0);
    expect(recoilOffset(RECOIL_KICK_MS)).toBeCloseTo(RECOIL_M, 12);
    expect(recoilOffset(RECOIL_MS)).toBe(0);
    expect(recoilOffset(RECOIL_MS + 100)).toBe(0);
    expect(RECOIL_M).toBeGreaterThanOrEqual(0.05);
    expect(RECOIL_M).toBeLessThanOrEqual(0.08);
    // Rising during the kick, falling after it, continuous throughout.
    let last = 0;
    for (let t = 1; t <= RECOIL_MS; t++) {
      const x = recoilOffset(t);
      if (t <= RECOIL_KICK_MS) expect(x).toBeGreaterThan(last);
      else expect(x).toBeLessThanOrEqual(last);
      expect(Math.abs(x - last)).toBeLessThan(0.1 * RECOIL_M);
      last = x;
    }
    // It arrives at rest: the last millisecond moves it by a hair.
    expect(recoilOffset(RECOIL_MS - 1)).toBeLessThan(1e-4);
  });
});

describe('flashStrength', () => {
  it('is full at the shot and gone by FLASH_MS (about 0.1 s)', () => {
    expect(flashStrength(0)).toBe(1);
    expect(flashStrength(FLASH_MS / 2)).toBeCloseTo(0.25, 12);
    expect(flashStrength(FLASH_MS)).toBe(0);
    expect(flashStrength(-1)).toBe(0);
    expect(flashStrength(NaN)).toBe(0);
    expect(FLASH_MS).toBeGreaterThanOrEqual(80);
    expect(FLASH_MS).toBeLessThanOrEqual(150);
  });
});

describe('cannonFrame', () => {
  it('finds the pivot above the stand, the floor under it, and the aim of the barrel capsule', () => {
    const frame = cannonFrame(cannonShapes(0.4, 0.3))!;
    expect(frame.pivot.x).toBeCloseTo(0, 9);
    expect(frame.pivot.y).toBeCloseTo(0.7, 9);
    expect(frame.pivot.z).toBeCloseTo(3.5, 9);
    expect(frame.floor).toBeCloseTo(-0.01, 9); // the post's rounded foot
    expect(frame.yaw).toBeCloseTo(0.4, 9);
    expect(frame.pitch).toBeCloseTo(0.3, 9);
    expect(frame.back).toBeCloseTo(0.25, 9);
    expect(frame.front).toBeCloseTo(0.45, 9);
    expect(frame.radius).toBe(0.12);
    expect(cannonFrame(new Float64Array(0))).toBeNull();
  });
});

describe('barrelProfile', () => {
  it('runs from the knob behind the breech to past the muzzle, about the capsule radius wide', () => {
    const profile = barrelProfile(0.25, 0.45, 0.12);
    expect(profile[0][0]).toBe(0); // closed at the knob's tip
    expect(profile[profile.length - 1][0]).toBe(0); // and at the bottom of the bore
    const ys = profile.map(([, y]) => y);
    expect(Math.min(...ys)).toBeLessThan(-0.25 - 0.12); // the knob behind the breech's cap
    expect(Math.max(...ys)).toBeGreaterThan(0.45); // the muzzle face past b
    const widest = Math.max(...profile.map(([r]) => r));
    expect(widest).toBeGreaterThan(0.12);
    expect(widest).toBeLessThan(0.14);
  });
});

describe('CannonView', () => {
  it('turns the barrel with the aim: its axis (−Z of the barrel) along the capsule a→b', () => {
    const sim = new FakeCannonSim();
    const view = new CannonView(sim, () => 0);
    for (const [yaw, pitch] of [
      [0, 0],
      [0.5, 0.2],
      [-1.2, 1.1],
      [0.3, -0.4],
    ]) {
      sim.yaw = yaw;
      sim.pitch = pitch;
      view.sync(sim);
      view.root.updateMatrixWorld(true);
      const barrel = view.root.getObjectByName('cannon-barrel') as THREE.Mesh;
      expect(barrel).toBe(view.barrel);
      const axis = new THREE.Vector3(0, 0, -1).transformDirection(barrel.matrixWorld);
      const d = [Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), -Math.cos(yaw) * Math.cos(pitch)];
      expect(axis.distanceTo(new THREE.Vector3(...d))).toBeLessThan(1e-9);
      const origin = new THREE.Vector3().setFromMatrixPosition(barrel.matrixWorld);
      expect(origin.distanceTo(new THREE.Vector3(0, 0.7, 3.5))).toBeLessThan(1e-9); // at the pivot
    }
    view.dispose();
  });

  it('recoils and flashes on wall time after fired(), and hides without the cannon', () => {
    const sim = new FakeCannonSim();
    let now = 1000;
    const view = new CannonView(sim, () => now);
    const flash = view.root.getObjectByName('cannon-flash')!;
    expect(view.barrel.position.z).toBe(0);
    expect(flash.visible).toBe(false);
    view.fired();
    now += RECOIL_KICK_MS;
    view.sync(sim);
    expect(view.barrel.position.z).toBeCloseTo(RECOIL_M, 12); // back along the axis
    expect(flash.visible).toBe(true);
    now += RECOIL_MS;
    view.sync(sim);
    expect(view.barrel.position.z).toBe(0);
    expect(flash.visible).toBe(false);
    sim.cannonPresent = false;
    view.sync(sim);
    expect(view.root.visible).toBe(false);
    expect(view.root.name).toBe('cannon');
    view.dispose();
  });
});
