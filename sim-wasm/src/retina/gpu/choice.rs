//! Which raycaster renders an ONV: the GPU when the `gpu` feature is compiled, an adapter
//! exists, is a hardware GPU (a software one such as lavapipe is slower than the CPU
//! raycaster: ~0.8 M against ~17 M rays/s on 2 cores) and the retina is large
//! (`GPU_MIN_PHOTORECEPTORS`), else the CPU; `RenderPath` forces either. The device is opened
//! once, on first use, and shared by clones (`slot.rs`).

use super::slot::GpuSlot;
use super::upload::{flatten_scene, SceneUpload};
use crate::error::{SimError, SimResult};
use crate::retina::layout::RetinaLayout;
use crate::retina::render_path::RenderPath;
use crate::sim::Simulation;

/// Photoreceptors per eye from which `RenderPath::Auto` prefers the GPU: below, the upload,
/// dispatch and readback (~1 ms) cost more than the CPU's raycast.
pub const GPU_MIN_PHOTORECEPTORS: usize = 20_000;

impl Simulation {
    /// Eye `name`'s scene flattened for the GPU at the current pose, with its retina.
    pub fn gpu_upload(&mut self, name: &str) -> SimResult<(SceneUpload, RetinaLayout, GpuSlot)> {
        let i = self.eye_index(name)?;
        let gpu = self.vision.gpu.clone();
        let v = self.prepare_view(i);
        Ok((flatten_scene(v.scene, v.view, &v.eye_to_world, v.layout.len(), v.ball), v.layout.clone(), gpu))
    }

    /// The shared device slot, for async callers (`GpuSlot::adapter`, `GpuSlot::render`).
    pub fn gpu_slot(&self) -> GpuSlot {
        self.vision.gpu.clone()
    }

    /// The GPU adapter ("name (type, backend)"), opening it if needed, or why there is none.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn gpu_adapter(&self) -> Result<String, String> {
        self.vision.gpu.with(|g| g.adapter().to_string())
    }

    /// Renders eye `i` on the GPU into `out` if the render path says so: `Ok(true)` done,
    /// `Ok(false)` use the CPU (small retina, no adapter under `Auto`).
    #[cfg(not(target_arch = "wasm32"))]
    pub(crate) fn render_onv_gpu(&mut self, i: usize, out: &mut [f32]) -> SimResult<bool> {
        let path = self.vision.render_path;
        if path == RenderPath::Cpu || (path == RenderPath::Auto && self.vision.layouts[i].len() < GPU_MIN_PHOTORECEPTORS) {
            return Ok(false);
        }
        let gpu = self.vision.gpu.clone();
        let v = self.prepare_view(i);
        let (upload, layout) = (flatten_scene(v.scene, v.view, &v.eye_to_world, v.layout.len(), v.ball), v.layout);
        let auto = path == RenderPath::Auto;
        match gpu.with(|g| if auto && g.is_software() { Err("a software adapter".to_string()) } else { pollster::block_on(g.render(&upload, layout)) }).and_then(|r| r) {
            Ok(onv) => {
                out.copy_from_slice(&onv);
                Ok(true)
            }
            Err(_) if path == RenderPath::Auto => Ok(false),
            Err(why) => Err(SimError::invalid("GPU render path", why, "an available GPU adapter (or RenderPath::Auto / Cpu)")),
        }
    }

    /// In wasm the GPU answers asynchronously (`onv_gpu`): `render_onv` uses the CPU.
    #[cfg(target_arch = "wasm32")]
    pub(crate) fn render_onv_gpu(&mut self, _i: usize, _out: &mut [f32]) -> SimResult<bool> {
        match self.vision.render_path {
            RenderPath::Gpu => Err(SimError::invalid("render path", "Gpu", "Auto or Cpu in wasm's synchronous onv (use the async onv_gpu)")),
            _ => Ok(false),
        }
    }
}
