//! The retina's raycast on the GPU (wgpu compute, feature `gpu`): the device and pipeline, the scene upload, and when to use it.

pub mod choice;
pub mod gpu_retina;
pub mod slot;
pub mod upload;

#[cfg(not(target_arch = "wasm32"))]
pub use gpu_retina::render_onv_gpu_blocking;
pub use gpu_retina::{render_onv_gpu, GpuRetina};
