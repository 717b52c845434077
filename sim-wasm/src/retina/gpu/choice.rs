//! Which raycaster renders an ONV: the GPU when the `gpu` feature is compiled, an adapter
//! exists, is a hardware GPU (a software one such as lavapipe is slower than the CPU
//! raycaster: ~0.8 M against ~17 M rays/s on 2 cores) and the retina is large
//! (`GPU_MIN_PHOTORECEPTORS`), else the CPU; `RenderPath`
//! forces either. The device is opened once, on first use, and shared by clones.

use std::sync::{Arc, Mutex};
use std::task::{Poll, Waker};

use super::upload::{flatten_scene, SceneUpload};
use super::GpuRetina;
use crate::error::{SimError, SimResult};
use crate::retina::layout::RetinaLayout;
use crate::retina::vision::RenderPath;
use crate::sim::Simulation;

/// Photoreceptors per eye from which `RenderPath::Auto` prefers the GPU: below, the upload,
/// dispatch and readback (~1 ms) cost more than the CPU's raycast.
pub const GPU_MIN_PHOTORECEPTORS: usize = 20_000;

/// The lazily opened device, shared by clones: opened on first use, then lent to one render
/// at a time. A render that finds it lent out waits (in wasm, `onv_gpu("left")` and
/// `onv_gpu("right")` may both be pending), so one device serves every caller.
#[derive(Clone, Debug, Default)]
pub struct GpuSlot(Arc<Mutex<Slot>>);

/// Where the device is, and who waits for it.
#[derive(Debug, Default)]
struct Slot {
    state: SlotState,
    waiters: Vec<Waker>,
}

#[derive(Debug, Default)]
enum SlotState {
    /// Not asked for yet (or a render that held it was dropped midway).
    #[default]
    Unopened,
    /// Lent to a render (or being opened).
    Lent,
    /// Idle, ready to lend.
    Ready(GpuRetina),
    /// Opening failed: why (the answer to every later call).
    Failed(String),
}

/// The device lent to one render; returned to the slot on drop (also when the future holding
/// it is dropped midway), and the waiters woken.
struct Lease<'a> {
    slot: &'a GpuSlot,
    gpu: Option<GpuRetina>,
    /// Why opening failed, if it did.
    failure: Option<String>,
}

impl Lease<'_> {
    fn gpu(&mut self) -> &mut GpuRetina {
        self.gpu.as_mut().expect("a lease holds the device once opened")
    }
}

impl Drop for Lease<'_> {
    fn drop(&mut self) {
        let mut slot = self.slot.0.lock().unwrap();
        slot.state = match (self.gpu.take(), self.failure.take()) {
            (Some(gpu), _) => SlotState::Ready(gpu),
            (None, Some(why)) => SlotState::Failed(why),
            (None, None) => SlotState::Unopened,
        };
        slot.waiters.drain(..).for_each(Waker::wake);
    }
}

impl GpuSlot {
    /// Lends the device, opening it first if needed; waits while another render holds it.
    async fn lease(&self) -> Result<Lease<'_>, String> {
        let must_open = std::future::poll_fn(|cx| {
            let mut slot = self.0.lock().unwrap();
            match std::mem::replace(&mut slot.state, SlotState::Lent) {
                SlotState::Ready(gpu) => Poll::Ready(Ok(Some(gpu))),
                SlotState::Unopened => Poll::Ready(Ok(None)),
                SlotState::Failed(why) => {
                    slot.state = SlotState::Failed(why.clone());
                    Poll::Ready(Err(why))
                }
                SlotState::Lent => {
                    slot.waiters.push(cx.waker().clone());
                    Poll::Pending
                }
            }
        })
        .await?;
        let mut lease = Lease { slot: self, gpu: must_open, failure: None };
        if lease.gpu.is_none() {
            match GpuRetina::new().await {
                Ok(gpu) => lease.gpu = Some(gpu),
                Err(why) => {
                    lease.failure = Some(why.clone());
                    return Err(why);
                }
            }
        }
        Ok(lease)
    }

    /// Runs `f` on the device, opening it first (blocking; native only).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn with<T>(&self, f: impl FnOnce(&mut GpuRetina) -> T) -> Result<T, String> {
        pollster::block_on(async { Ok(f(self.lease().await?.gpu())) })
    }

    /// The adapter ("name (type, backend)"), opening the device if needed, or why there is none.
    pub async fn adapter(&self) -> Result<String, String> {
        Ok(self.lease().await?.gpu().adapter().to_string())
    }

    /// Renders `upload` for `layout`, opening the device first (async: wasm and native).
    pub async fn render(&self, upload: &SceneUpload, layout: &RetinaLayout) -> Result<Vec<f32>, String> {
        self.lease().await?.gpu().render(upload, layout).await
    }
}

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
