//! Model description formats for other tools: URDF (Pinocchio, RViz) and MJCF (MuJoCo).

pub mod mjcf;
pub mod urdf;

pub use mjcf::to_mjcf;
pub use urdf::to_urdf;
