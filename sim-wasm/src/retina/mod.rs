//! Eyes and retinas (thesis 4.2): eye model, photoreceptor layout, ray casting, Phong shading, optic nerve vectors.

pub mod eye;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod layout;
pub mod onv;
pub mod raycast;
pub mod render_path;
pub mod saccade;
pub mod shading;
pub mod sight;
pub mod synth;
pub mod vision;

pub use eye::Eye;
pub use layout::{RetinaLayout, RetinaParams};
pub use render_path::RenderPath;
pub use saccade::EyeMotion;
pub use vision::Vision;
