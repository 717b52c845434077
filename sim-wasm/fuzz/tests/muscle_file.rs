//! The muscle-file loader (`Simulation::load_muscles`, which the wasm and Python bindings call)
//! under edited files. A malformed file is refused with a message naming the muscle and the
//! field, and the simulation keeps its muscles and its state; an accepted file gives every
//! muscle a finite, positive rest length and a simulation whose numbers stay finite as it
//! steps with activations and reflexes on, holds each group's pose and runs the oracle.

use homunculus_sim::muscle::GROUPS;
use homunculus_sim::Simulation;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use sim_wasm_fuzz::cases::config;
use sim_wasm_fuzz::fixtures::busy_simulation;
use sim_wasm_fuzz::muscle_file::{accepted_variant, malformed_file, one_character_replaced, EditedFile, Expect};
use sim_wasm_fuzz::observed::{first_bad_number, Observed};

/// Loads `file` into a copy of the busy human and checks the outcome against `file.expect`.
fn check_load(file: &EditedFile) -> Result<(), TestCaseError> {
    let mut sim = busy_simulation().clone();
    let before = Observed::of(&sim);
    match (sim.load_muscles(&file.text), &file.expect) {
        (Err(e), Expect::Accepted) => Err(TestCaseError::fail(format!("refused a valid file: {}", e.message))),
        (Err(e), expect) => {
            let words = match expect {
                Expect::Refused(words) => words.clone(),
                _ => vec!["muscle file".to_string()],
            };
            for word in &words {
                prop_assert!(e.message.contains(word.as_str()), "{:?} does not name {:?}", e.message, word);
            }
            let after = Observed::of(&sim);
            prop_assert!(after == before, "a refused file changed the {}", after.first_difference(&before).unwrap_or("?"));
            Ok(())
        }
        (Ok(()), Expect::Refused(words)) => Err(TestCaseError::fail(format!("accepted a file that must be refused for {words:?}"))),
        (Ok(()), expect) => check_accepted(&mut sim, &file.text, *expect == Expect::Accepted),
    }
}

/// The simulation after an accepted file: one muscle per entry, finite positive rest lengths,
/// finite numbers through stepping, holding and the oracle; for a `plausible` file (within a
/// factor of the shipped set) also no divergence.
fn check_accepted(sim: &mut Simulation, text: &str, plausible: bool) -> Result<(), TestCaseError> {
    let doc: serde_json::Value = serde_json::from_str(text).map_err(|e| TestCaseError::fail(format!("accepted text that is not JSON: {e}")))?;
    let n = sim.muscles().len();
    prop_assert_eq!(n, doc["muscles"].as_array().map_or(0, Vec::len), "one muscle per entry");
    for (d, p) in sim.muscles().defs.iter().zip(&sim.muscles().params) {
        let hill = [p.rest_length, p.ks, p.kd, p.kmax, p.lm, p.vm];
        prop_assert!(hill.iter().all(|x| x.is_finite()) && p.rest_length > 0.0, "muscle {}: Hill constants {:?} (rest length must be finite and > 0)", d.name, hill);
    }
    let warnings = sim.warnings().len();
    let stage = |sim: &mut Simulation, what: &str| -> Result<(), TestCaseError> {
        if let Some(bad) = first_bad_number(sim) {
            return Err(TestCaseError::fail(format!("after {what}: {bad}")));
        }
        if plausible {
            prop_assert_eq!(sim.warnings().len(), warnings, "after {}: {:?}", what, sim.warnings().last());
        }
        Ok(())
    };
    sim.set_activations(&vec![0.3; n]).map_err(|e| TestCaseError::fail(e.message))?;
    sim.set_reflex(1.0).map_err(|e| TestCaseError::fail(e.message))?;
    sim.step(10).map_err(|e| TestCaseError::fail(e.message))?;
    stage(sim, "10 steps at activation 0.3 with reflex gain 1")?;
    for group in GROUPS {
        match sim.hold_pose(group) {
            Ok(residual) => prop_assert!(residual.is_finite(), "hold_pose({}) residual {}", group, residual),
            Err(e) => prop_assert!(e.message.contains("muscle"), "hold_pose({group}): {:?}", e.message),
        }
    }
    sim.step(5).map_err(|e| TestCaseError::fail(e.message))?;
    stage(sim, "holding every group's pose")?;
    sim.set_controller("oracle").map_err(|e| TestCaseError::fail(e.message))?;
    sim.step(20).map_err(|e| TestCaseError::fail(e.message))?;
    stage(sim, "20 oracle steps")
}

proptest! {
    #![proptest_config(config(48))]

    #[test]
    fn malformed_muscle_files_are_refused_by_name_and_change_nothing(file in malformed_file()) {
        check_load(&file)?;
    }

    #[test]
    fn a_file_with_one_character_replaced_is_refused_by_name_or_steps_finite(file in one_character_replaced()) {
        check_load(&file)?;
    }
}

proptest! {
    #![proptest_config(config(12))]

    #[test]
    fn accepted_muscle_files_give_finite_rest_lengths_and_step_finite(file in accepted_variant()) {
        check_load(&file)?;
    }
}
