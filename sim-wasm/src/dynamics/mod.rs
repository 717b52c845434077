//! Rigid-body dynamics of a kinematic tree of revolute joints: the model, its workspace and one file per algorithm.

pub mod aba;
pub mod contact;
pub mod crba;
pub mod energy;
pub mod implicit_euler;
pub mod jacobian;
pub mod kinematics;
pub mod ltdl;
pub mod model;
pub mod point_impulse;
pub mod rnea;
pub mod support;

pub use support::{ContactPoint, Support};
pub use model::{Body, Capsule, Data, EndEffector, EyeMount, JointSpring, Model, ModelBuilder};
