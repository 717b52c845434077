//! One call of the simulator's public API with arbitrary arguments: every method the wasm
//! (`src/wasm/`) and Python (`src/python/`) bindings pass outside input to, with the words a
//! refusal's message must contain to name the argument.

use homunculus_sim::muscle::GROUPS;
use homunculus_sim::retina::RetinaParams;
use homunculus_sim::{SimError, Simulation};
use proptest::prelude::*;

use crate::fixtures::default_simulation;
use crate::muscle_file::{malformed_file, EditedFile};
use crate::numbers::{any_f64, mostly_in, name_from, vector_of};

/// Most physics steps one fuzzed `step` call runs: `steps_from_f64` accepts up to 10⁶, which
/// would spend a minute on one case.
pub const MAX_FUZZED_STEPS: u64 = 20;

const EYES: &[&str] = &["left", "right"];
const LIMBS: &[&str] = &["left_arm", "right_arm", "left_leg", "right_leg"];
const CONTROLLERS: &[&str] = &["none", "oracle", "external"];

/// A call and its arguments.
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub enum Call {
    SetDt(f64),
    /// `step` as JavaScript calls it: the count as a float, through `steps_from_f64`.
    Step(f64),
    SetQ(Vec<f64>),
    SetQd(Vec<f64>),
    SetJointTorques(Vec<f64>),
    SetActivations(Vec<f64>),
    SetReflex(f64),
    SetGroupActive(String, bool),
    HoldPose(String),
    SetGroupVoluntary(String, Vec<f64>, f64),
    Proprioception(String),
    SetBall([f64; 3], [f64; 3], f64),
    SetBallColor([f64; 3]),
    FireCannon(f64, f64, f64),
    AimCannonAt([f64; 3], f64),
    SetCannonPresent(bool),
    AddSlope([f64; 3], f64),
    SetEyeAngles(String, f64, f64),
    SetEyeTarget(String, f64, f64),
    SetRetina(usize, usize),
    Onv(String),
    PhotoreceptorDirections(String, usize),
    SetController(String),
    SetHeadTarget(f64, f64),
    SetLimbTarget(String, Option<[f64; 3]>),
    SetHeadTargetToward([f64; 3]),
    HeadAnglesToward([f64; 3]),
    EyeAnglesToward(String, [f64; 3]),
    RetinalAnglesToward(String, [f64; 3]),
    EndEffector(String),
    RestEndEffectors,
    /// A muscle file the loader must refuse (`muscle_file::malformed_file`).
    LoadMalformedMuscles(EditedFile),
    Reset,
}

impl Call {
    /// Runs the call on `sim`; Ok carries the numbers it returned (they must be finite).
    pub fn apply(&self, sim: &mut Simulation) -> Result<Vec<f64>, SimError> {
        let none = |r: Result<(), SimError>| r.map(|()| Vec::new());
        let pair = |r: Result<(f64, f64), SimError>| r.map(|(a, b)| vec![a, b]);
        match self {
            Call::SetDt(dt) => none(sim.set_dt(*dt)),
            Call::Step(n) => {
                let n = Simulation::steps_from_f64(*n)?;
                none(sim.step(n.min(MAX_FUZZED_STEPS)))
            }
            Call::SetQ(q) => none(sim.set_q(q)),
            Call::SetQd(qd) => none(sim.set_qd(qd)),
            Call::SetJointTorques(tau) => none(sim.set_joint_torques(tau)),
            Call::SetActivations(a) => none(sim.set_activations(a)),
            Call::SetReflex(gain) => none(sim.set_reflex(*gain)),
            Call::SetGroupActive(group, active) => none(sim.set_group_active(group, *active)),
            Call::HoldPose(group) => sim.hold_pose(group).map(|r| vec![r]),
            Call::SetGroupVoluntary(group, a, gain) => none(sim.set_group_voluntary(group, a, *gain)),
            Call::Proprioception(group) => sim.proprioception(group),
            Call::SetBall(p, v, r) => none(sim.set_ball(*p, *v, *r)),
            Call::SetBallColor(c) => none(sim.set_ball_color(*c)),
            Call::FireCannon(speed, yaw, pitch) => none(sim.fire_cannon(*speed, *yaw, *pitch)),
            Call::AimCannonAt(p, speed) => pair(sim.aim_cannon_at(*p, *speed)),
            Call::SetCannonPresent(present) => {
                sim.set_cannon_present(*present);
                Ok(Vec::new())
            }
            Call::AddSlope(normal, offset) => none(sim.world_mut().add_slope(*normal, *offset)),
            Call::SetEyeAngles(eye, t, p) => none(sim.set_eye_angles(eye, *t, *p)),
            Call::SetEyeTarget(eye, t, p) => none(sim.set_eye_target(eye, *t, *p)),
            // The bindings keep the current seed, which is not public; the counts are what is fuzzed.
            Call::SetRetina(rings, angles) => none(sim.set_retina(RetinaParams::with_counts(*rings, *angles), 0)),
            Call::Onv(eye) => sim.onv(eye).map(|v| v.iter().map(|&x| x as f64).collect()),
            Call::PhotoreceptorDirections(eye, stride) => sim.photoreceptor_directions(eye, *stride),
            Call::SetController(name) => none(sim.set_controller(name)),
            Call::SetHeadTarget(t, p) => none(sim.set_head_target(*t, *p)),
            Call::SetLimbTarget(limb, target) => none(sim.set_limb_target(limb, *target)),
            Call::SetHeadTargetToward(p) => pair(sim.set_head_target_toward(*p)),
            Call::HeadAnglesToward(p) => pair(sim.head_angles_toward(*p)),
            Call::EyeAnglesToward(eye, p) => pair(sim.eye_angles_toward(eye, *p)),
            Call::RetinalAnglesToward(eye, p) => pair(sim.retinal_angles_toward(eye, *p)),
            Call::EndEffector(limb) => sim.end_effector(limb).map(|p| p.to_vec()),
            Call::RestEndEffectors => sim.rest_end_effectors().map(|p| p.iter().flatten().copied().collect()),
            Call::LoadMalformedMuscles(file) => none(sim.load_muscles(&file.text)),
            Call::Reset => {
                sim.reset();
                Ok(Vec::new())
            }
        }
    }

    /// The words one of which a refusal's message must contain: the argument's name as the
    /// message gives it. Empty for calls that cannot be refused.
    pub fn argument_names(&self) -> &'static [&'static str] {
        match self {
            Call::SetDt(_) => &["dt"],
            Call::Step(_) => &["step: n"],
            Call::SetQ(_) => &["q length", "q["],
            Call::SetQd(_) => &["qd length", "qd["],
            Call::SetJointTorques(_) => &["tau length", "tau["],
            Call::SetActivations(_) => &["activations"],
            Call::SetReflex(_) => &["reflex gain"],
            Call::SetGroupActive(..) | Call::Proprioception(_) => &["muscle group"],
            Call::HoldPose(_) => &["muscle group", "muscle optimisation"],
            Call::SetGroupVoluntary(..) => &["muscle group", "activations", "reflex gain"],
            Call::SetBall(..) => &["ball position", "ball velocity", "ball radius"],
            Call::SetBallColor(_) => &["ball color"],
            Call::FireCannon(..) => &["cannon speed", "cannon yaw", "cannon pitch"],
            Call::AimCannonAt(..) => &["aim point", "cannon speed"],
            Call::AddSlope(..) => &["slope normal", "slope offset"],
            Call::SetEyeAngles(..) | Call::SetEyeTarget(..) => &["eye"],
            Call::SetRetina(..) => &["retina counts"],
            Call::Onv(_) => &["eye"],
            Call::PhotoreceptorDirections(..) => &["eye", "stride"],
            Call::SetController(_) => &["controller"],
            Call::SetHeadTarget(..) => &["head target theta", "head target phi"],
            Call::SetLimbTarget(..) => &["limb", "target"],
            Call::SetHeadTargetToward(_) | Call::HeadAnglesToward(_) => &["look-at point", "head target"],
            Call::EyeAnglesToward(..) | Call::RetinalAnglesToward(..) => &["eye", "foveation point"],
            Call::EndEffector(_) => &["limb"],
            Call::LoadMalformedMuscles(_) => &["muscle file"],
            Call::SetCannonPresent(_) | Call::Reset | Call::RestEndEffectors => &[],
        }
    }

    /// True for calls that only read the state (their Ok must leave it as it was too).
    pub fn is_query(&self) -> bool {
        matches!(
            self,
            Call::Proprioception(_)
                | Call::Onv(_)
                | Call::PhotoreceptorDirections(..)
                | Call::HeadAnglesToward(_)
                | Call::EyeAnglesToward(..)
                | Call::RetinalAnglesToward(..)
                | Call::EndEffector(_)
                | Call::RestEndEffectors
        )
    }
}

fn point(entry: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = [f64; 3]> {
    [entry.clone(), entry.clone(), entry]
}

/// A group's muscle count in the shipped set, or 3 for a name that is not a group.
fn group_size(group: &str) -> usize {
    default_simulation().muscle_group(group).map_or(3, |m| m.len())
}

/// Any call, arguments drawn to be valid about half the time and otherwise awkward: NaN, ±∞,
/// huge and tiny numbers, wrong lengths, near-miss names.
pub fn any_call() -> impl Strategy<Value = Call> {
    let sim = default_simulation();
    let nv = sim.nv();
    let muscles = sim.muscles().len();
    let angle = || mostly_in(-1.6, 1.6);
    let metres = || mostly_in(-3.0, 3.0);
    let group = || name_from(&GROUPS);
    let eye = || name_from(EYES);
    let limb = || name_from(LIMBS);
    let count = || prop_oneof![4 => 0usize..120, 1 => any::<usize>(), 1 => Just(usize::MAX), 1 => Just(2001)];
    let arms: Vec<(u32, BoxedStrategy<Call>)> = vec![
        (2, mostly_in(0.0, 0.011).prop_map(Call::SetDt).boxed()),
        (8, prop_oneof![3 => (1u32..=20).prop_map(f64::from), 1 => any_f64()].prop_map(Call::Step).boxed()),
        (3, vector_of(nv, -1.5, 1.5).prop_map(Call::SetQ).boxed()),
        (3, vector_of(nv, -5.0, 5.0).prop_map(Call::SetQd).boxed()),
        (2, vector_of(nv, -20.0, 20.0).prop_map(Call::SetJointTorques).boxed()),
        (3, vector_of(muscles, -0.5, 1.5).prop_map(Call::SetActivations).boxed()),
        (2, mostly_in(0.0, 2.0).prop_map(Call::SetReflex).boxed()),
        (2, (group(), any::<bool>()).prop_map(|(g, a)| Call::SetGroupActive(g, a)).boxed()),
        (1, group().prop_map(Call::HoldPose).boxed()),
        (
            2,
            group()
                .prop_flat_map(|g| {
                    let n = group_size(&g);
                    (Just(g), vector_of(n, 0.0, 1.0), mostly_in(0.0, 2.0))
                })
                .prop_map(|(g, a, gain)| Call::SetGroupVoluntary(g, a, gain))
                .boxed(),
        ),
        (1, group().prop_map(Call::Proprioception).boxed()),
        (3, (point(metres()), point(mostly_in(-10.0, 10.0)), mostly_in(0.0, 0.3)).prop_map(|(p, v, r)| Call::SetBall(p, v, r)).boxed()),
        (1, point(mostly_in(0.0, 1.0)).prop_map(Call::SetBallColor).boxed()),
        (3, (mostly_in(0.0, 31.0), angle(), angle()).prop_map(|(s, y, p)| Call::FireCannon(s, y, p)).boxed()),
        (2, (point(metres()), mostly_in(0.0, 31.0)).prop_map(|(p, s)| Call::AimCannonAt(p, s)).boxed()),
        (1, any::<bool>().prop_map(Call::SetCannonPresent).boxed()),
        (1, (point(mostly_in(-1.0, 1.0)), metres()).prop_map(|(n, o)| Call::AddSlope(n, o)).boxed()),
        (2, (eye(), angle(), angle()).prop_map(|(e, t, p)| Call::SetEyeAngles(e, t, p)).boxed()),
        (2, (eye(), angle(), angle()).prop_map(|(e, t, p)| Call::SetEyeTarget(e, t, p)).boxed()),
        (1, (count(), count()).prop_map(|(r, a)| Call::SetRetina(r, a)).boxed()),
        (1, eye().prop_map(Call::Onv).boxed()),
        (1, (eye(), prop_oneof![0usize..4, Just(usize::MAX), any::<usize>()]).prop_map(|(e, s)| Call::PhotoreceptorDirections(e, s)).boxed()),
        (2, name_from(CONTROLLERS).prop_map(Call::SetController).boxed()),
        (2, (angle(), angle()).prop_map(|(t, p)| Call::SetHeadTarget(t, p)).boxed()),
        (2, (limb(), prop::option::of(point(metres()))).prop_map(|(l, t)| Call::SetLimbTarget(l, t)).boxed()),
        (1, point(metres()).prop_map(Call::SetHeadTargetToward).boxed()),
        (1, point(metres()).prop_map(Call::HeadAnglesToward).boxed()),
        (1, (eye(), point(metres())).prop_map(|(e, p)| Call::EyeAnglesToward(e, p)).boxed()),
        (1, (eye(), point(metres())).prop_map(|(e, p)| Call::RetinalAnglesToward(e, p)).boxed()),
        (1, limb().prop_map(Call::EndEffector).boxed()),
        (1, Just(Call::RestEndEffectors).boxed()),
        (1, malformed_file().prop_map(Call::LoadMalformedMuscles).boxed()),
        (1, Just(Call::Reset).boxed()),
    ];
    proptest::strategy::Union::new_weighted(arms)
}
