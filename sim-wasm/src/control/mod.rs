//! Voluntary control: the controller choice and targets, IK tasks, the oracle (thesis §3.3), the teacher's targeting and the motor-data synthesis (eq. 3.11).

pub mod controller;
pub mod ik;
pub mod interception;
pub mod look_at;
pub mod oracle;
pub mod policy;
pub mod sensorimotor;
pub mod synth;
pub mod task;
pub mod teacher;

pub use controller::{Controller, ControllerKind, CONTROL_RATE_HZ, LIMBS};
