//! `GpuSlot`: the GPU device, opened once on first use and shared by clones of the
//! simulation, lent to one render at a time.

use std::sync::{Arc, Mutex};
use std::task::{Poll, Waker};

use super::gpu_retina::GpuRetina;
use super::upload::SceneUpload;
use crate::retina::layout::RetinaLayout;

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
