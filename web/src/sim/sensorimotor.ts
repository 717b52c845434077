/**
 * The queries and commands of the sensorimotor cycle (thesis Fig. 4.13;
 * cycle/sensorimotor_cycle.ts) on one simulation: where the skull points, the angles that
 * foveate a point, the rest posture's end effectors, a group's proprioception and voluntary
 * activations, and the teacher's tick. `Simulation.sensorimotor` holds one; the Rust side is
 * sim-wasm/src/control/sensorimotor.rs and teacher.rs.
 */
import type { Simulation as WasmSimulation } from '../../../sim-wasm/pkg/homunculus_sim.js';
import type { Vec3 } from '../math/vec3';
import { LIMBS, type Limb } from './body_names';
import { checkedString, guard } from './wasm_call';

/** The cycle's view of one simulation (it shares the simulation's wasm handle). */
export class Sensorimotor {
  /** `live` returns the simulation's wasm handle, throwing once the simulation is freed. */
  constructor(private readonly live: () => WasmSimulation) {}

  /**
   * Skull → world rotation now, row-major 3 × 3 (9 numbers): a skull-frame vector v (+X
   * toward the human's left, +Y up, +Z forward when the head is level) is R·v in the world.
   */
  skullRotation(): Float64Array {
    return guard(() => Float64Array.from(this.live().skull_rotation()));
  }
  /**
   * The eye angles [θ, φ] (rad, in the skull, clamped to ±π/2) that put world point p (m)
   * on `eye`'s optical axis through its centre: the oracle's saccade target. Throws naming a
   * bad eye or point.
   */
  foveatingAngles(eye: string, p: readonly number[]): [number, number] {
    const [theta, phi] = guard(() => this.live().foveating_angles(checkedString('eye', eye), Float64Array.from(p)));
    return [theta, phi];
  }
  /**
   * Where world point p (m) lies on `eye`'s retina: the retinal angles [α, β] (rad) an eye at
   * (0, 0) would turn by, in the eye's own frame — what the foveation labels are defined by
   * (cycle/gaze.ts turns them into a saccade target). Throws naming a bad eye or point.
   */
  retinalAngles(eye: string, p: readonly number[]): [number, number] {
    const [alpha, beta] = guard(() => this.live().retinal_angles(checkedString('eye', eye), Float64Array.from(p)));
    return [alpha, beta];
  }
  /**
   * One tick of the teacher (the cycle's oracle targeting; web/src/sim/teacher.ts types it):
   * `settings` and the returned numbers as the wasm `teacher_tick` lays them out. Throws naming
   * a bad setting; nothing changes then.
   */
  teacherTickFlat(settings: Float64Array, limbChoice: string): Float64Array {
    return guard(() => Float64Array.from(this.live().teacher_tick(settings, checkedString('limbChoice', limbChoice))));
  }
  /** The teacher forgets its planes and the limb reaching (a new scene or mode). */
  teacherReset(): void {
    guard(() => this.live().teacher_reset());
  }
  /**
   * Each limb's end effector at its natural (rest) posture (world, m), in LIMBS order. The rest
   * posture and the trunk are fixed, so the cycle reads these once per scene.
   */
  restEndEffectors(): Record<Limb, Vec3> {
    const flat = guard(() => this.live().rest_end_effectors());
    return Object.fromEntries(LIMBS.map((limb, k) => [limb, [flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]]])) as Record<Limb, Vec3>;
  }
  /**
   * A muscle group's proprioception: the angles (rad) of the joints its muscles cross, root
   * first, then their speeds (rad/s) — the motor networks' last inputs. Throws naming a bad group.
   */
  proprioception(group: string): Float64Array {
    return guard(() => this.live().proprioception(checkedString('group', group)));
  }
  /**
   * Voluntary activations of one muscle group (its muscles in muscleGroupIds() order),
   * clipped to [0, 1], with a reflex of gain `reflexGain` (≥ 0; 0 = off) around the current
   * pose (eqs. 3.8–3.10). Throws naming a bad group, length, NaN or gain; nothing changes then.
   */
  setGroupVoluntary(group: string, activations: Float64Array | number[], reflexGain: number): void {
    guard(() => this.live().set_group_voluntary(checkedString('group', group), Float64Array.from(activations), reflexGain));
  }
}
