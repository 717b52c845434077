//! Every public entry the bindings pass outside input to (`api_call::Call`), with arbitrary
//! arguments: NaN, ±∞, huge and subnormal numbers, wrong lengths, near-miss names. A refused
//! call returns an error naming the argument, and the simulation is as it was (its observable
//! state now, and after a few steps, which shows any hidden target it might have set); an
//! accepted one returns finite numbers and leaves a simulation whose numbers stay finite as it
//! steps. A sequence of calls keeps all of that; the dynamics entries (`rnea`, `crba`, `aba`,
//! behind `check_joint_vector`) and the step count (`steps_from_f64`) are checked alone.

use homunculus_sim::dynamics::{aba::aba, crba::crba, rnea::rnea, Data};
use homunculus_sim::sim::MAX_STEPS_PER_CALL;
use homunculus_sim::{SimError, Simulation};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use sim_wasm_fuzz::api_call::{any_call, Call};
use sim_wasm_fuzz::cases::config;
use sim_wasm_fuzz::fixtures::{busy_simulation, default_simulation};
use sim_wasm_fuzz::muscle_file::Expect;
use sim_wasm_fuzz::numbers::{any_f64, vector_of};
use sim_wasm_fuzz::observed::{first_bad_number, Observed};

/// The refusal of `call` names one of its arguments and says what was expected (a muscle
/// file's refusal: the words its edit calls for, `muscle_file::Expect`).
fn check_refusal(call: &Call, e: &SimError) -> Result<(), TestCaseError> {
    if let Call::LoadMalformedMuscles(file) = call {
        if let Expect::Refused(words) = &file.expect {
            for word in words {
                prop_assert!(e.message.contains(word.as_str()), "{:?} does not name {:?}", e.message, word);
            }
        }
        return Ok(());
    }
    let names = call.argument_names();
    prop_assert!(names.iter().any(|n| e.message.contains(n)), "{:?} names none of {:?}", e.message, names);
    // A pose no activations in [0, 1] can hold is the solver's answer, not a bad argument.
    let solver = matches!(call, Call::HoldPose(_)) && e.message.starts_with("muscle optimisation");
    prop_assert!(solver || e.message.contains(" must "), "{:?} does not say what was expected", e.message);
    Ok(())
}

/// Runs `call` on `sim` and checks its outcome, against a copy of `sim` from before the call.
fn check_call(call: &Call, sim: &mut Simulation) -> Result<(), TestCaseError> {
    let reference = sim.clone();
    let before = Observed::of(sim);
    match call.apply(sim) {
        Err(e) => {
            check_refusal(call, &e)?;
            let after = Observed::of(sim);
            prop_assert!(after == before, "refused {:?} ({}) but changed the {}", call, e.message, after.first_difference(&before).unwrap_or("?"));
            // Hidden state (saccade, head and limb targets) shows after a few steps.
            let (mut a, mut b) = (sim.clone(), reference);
            a.step(3).unwrap();
            b.step(3).unwrap();
            let (oa, ob) = (Observed::of(&a), Observed::of(&b));
            prop_assert!(oa == ob, "refused {:?} ({}) but 3 steps later the {} differs", call, e.message, oa.first_difference(&ob).unwrap_or("?"));
        }
        Ok(out) => {
            if let Some((i, x)) = out.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(TestCaseError::fail(format!("{call:?} returned {x} at {i}")));
            }
            if call.is_query() {
                let after = Observed::of(sim);
                prop_assert!(after == before, "the query {:?} changed the {}", call, after.first_difference(&before).unwrap_or("?"));
            }
            if let Some(bad) = first_bad_number(sim) {
                return Err(TestCaseError::fail(format!("after {call:?}: {bad}")));
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(192))]

    #[test]
    fn a_call_is_refused_by_name_with_the_state_kept_or_accepted_with_finite_numbers(call in any_call()) {
        let mut sim = busy_simulation().clone();
        check_call(&call, &mut sim)?;
        sim.step(3).unwrap();
        if let Some(bad) = first_bad_number(&sim) {
            return Err(TestCaseError::fail(format!("3 steps after {call:?}: {bad}")));
        }
    }

    #[test]
    fn the_step_count_is_an_integer_in_range_or_refused_by_name(n in any_f64()) {
        match Simulation::steps_from_f64(n) {
            Ok(k) => prop_assert!(n.fract() == 0.0 && (1.0..=MAX_STEPS_PER_CALL as f64).contains(&n) && k as f64 == n, "{} became {}", n, k),
            Err(e) => {
                prop_assert!(!(n.is_finite() && n.fract() == 0.0 && (1.0..=MAX_STEPS_PER_CALL as f64).contains(&n)), "refused {}", n);
                prop_assert!(e.message.contains("step: n"), "{:?}", e.message);
            }
        }
    }

    #[test]
    fn dynamics_arguments_are_checked_and_moderate_ones_give_finite_answers(
        q in vector_of(default_simulation().nv(), -3.0, 3.0),
        qd in vector_of(default_simulation().nv(), -10.0, 10.0),
        x in vector_of(default_simulation().nv(), -100.0, 100.0),
    ) {
        let sim = default_simulation();
        let vectors = [("q", &q), ("qd", &qd), ("qdd", &x)];
        let checks: Vec<_> = vectors.iter().map(|(name, v)| (name, sim.check_joint_vector(name, v))).collect();
        if let Some((name, Err(e))) = checks.iter().find(|(_, r)| r.is_err()) {
            prop_assert!(e.message.starts_with(&format!("{name} length")) || e.message.starts_with(&format!("{name}[")), "{:?} does not name {}", e.message, name);
            return Ok(());
        }
        // As the wasm bindings call them (src/wasm/simulation.rs): into a scratch workspace.
        let model = sim.model();
        let mut data = Data::new(model);
        let answers = [rnea(model, &mut data, &q, &qd, &x).to_vec(), crba(model, &mut data, &q).to_vec(), aba(model, &mut data, &q, &qd, &x).to_vec()];
        let moderate = [&q, &qd, &x].iter().all(|v| v.iter().all(|e| e.abs() <= 1e3));
        if moderate {
            for (name, answer) in ["rnea", "crba", "aba"].iter().zip(&answers) {
                prop_assert!(answer.iter().all(|a| a.is_finite()), "{} gave a non-finite answer", name);
            }
        }
    }
}

proptest! {
    #![proptest_config(config(24))]

    #[test]
    fn a_sequence_of_calls_keeps_every_number_finite_and_refusals_harmless(calls in prop::collection::vec(any_call(), 1..16)) {
        let mut sim = busy_simulation().clone();
        for call in &calls {
            check_call(call, &mut sim)?;
        }
    }
}
