//! The simulations and the muscle document the properties start from, built once per test
//! binary and cloned by each case.

use std::sync::OnceLock;

use homunculus_sim::muscle::DEFAULT_MUSCLES_JSON;
use homunculus_sim::Simulation;
use serde_json::Value;

/// The shipped muscle file, parsed.
pub fn default_document() -> &'static Value {
    static DOC: OnceLock<Value> = OnceLock::new();
    DOC.get_or_init(|| serde_json::from_str(DEFAULT_MUSCLES_JSON).expect("the shipped muscle file is JSON"))
}

/// The human as `Simulation::new` builds it.
pub fn default_simulation() -> &'static Simulation {
    static SIM: OnceLock<Simulation> = OnceLock::new();
    SIM.get_or_init(Simulation::new)
}

/// The human in motion, with state in every part a call could disturb: the neck's holding
/// pattern, the left arm half activated with reflexes on, the eyes turned and saccading, a ball
/// in flight, the oracle pursuing a target for the right leg (so that a head or limb target
/// set by mistake shows in the next steps), 50 steps in.
pub fn busy_simulation() -> &'static Simulation {
    static SIM: OnceLock<Simulation> = OnceLock::new();
    SIM.get_or_init(|| {
        let mut sim = Simulation::new();
        sim.hold_pose("neck").expect("the neck holds");
        let arm = sim.muscle_group("left_arm").expect("a left arm").len();
        sim.set_group_voluntary("left_arm", &vec![0.5; arm], 0.5).expect("arm activations");
        sim.set_eye_angles("left", 0.1, -0.05).expect("eye angles");
        sim.set_eye_target("right", -0.2, 0.1).expect("eye target");
        sim.set_ball([0.2, 1.5, 1.5], [0.0, 0.5, -2.0], 0.06).expect("a ball");
        sim.set_limb_target("right_leg", Some([0.1, 0.3, 0.5])).expect("a leg target");
        sim.set_controller("oracle").expect("the oracle");
        sim.step(50).expect("50 steps");
        sim
    })
}
