//! `GpuRetina`: the retina's raycast as a wgpu compute pass (`raycast.wgsl`), the same ONV as
//! the CPU path (`onv::render_onv`) for large retinas, on Vulkan natively (Mesa's lavapipe
//! where there is no GPU) and on WebGPU in the browser.
//!
//! **f32 against f64.** The shader repeats the CPU's rays, tests and shading in f32
//! (relative rounding 6e-8 instead of 1e-16). Smooth quantities — Phong terms, the covered
//! fraction w, the blend w·I_ball + (1 − w)·I_rest — then differ by a few 1e-7 (colours are
//! sums of O(1) terms), far below 1e-3. What would lose more is rewritten (`upload.rs`,
//! `raycast.wgsl`): positions are relative to the pupil; the ball's angle δ from a ray is
//! atan2(|d × u|, d·u) in the eye frame, with a ~1-ulp atan (acos near 1, or WGSL's atan2 at
//! its allowed 4096 ulp, err by 1e-5–3e-4 rad, more than a foveal aperture of ~5e-5 rad);
//! the covered fraction uses circular segments with a series (the lens formula cancels when
//! the aperture is far smaller than the ball); sphere, capsule and cylinder tests use the
//! stable discriminant r² − |q|² (q: closest approach), since the f64 form b² − a·c cancels
//! at silhouettes and would move them by ~1e-4 rad, flipping a few rays per 10⁵ between body,
//! ball and floor. sin and cos are polynomials too: WGSL allows its built-ins 2^-11 absolute
//! error, and SwiftShader's are that loose, enough to move the ray aimed just inside a grazed
//! ball's silhouette off the ball (|Δ| 1.6e-3 in Chrome with the built-ins). What remains at a silhouette
//! or shadow edge is ~1e-7 rad, so a ray flips only when it grazes an edge that closely: none
//! of the 10⁵-photoreceptor frames tested does. Measured max |Δ| per value: ≈ 2e-5 on
//! lavapipe (`tests/retina_gpu.rs`), ≈ 2e-5 on Chrome's WebGPU over SwiftShader
//! (`tests/wasm_gpu.rs`).

use std::sync::{Arc, Mutex};

use super::upload::{self, flatten_scene, receptor_words, SceneUpload, RECEPTOR_WORDS};
use crate::retina::layout::{RetinaLayout, RetinaParams};
use crate::retina::raycast::{Scene, Viewpoint};
use crate::spatial::Mat3;

/// Invocations per workgroup (`@workgroup_size` in the shader).
const WORKGROUP: u32 = 64;
/// Most workgroups along one dispatch dimension (WebGPU's guaranteed limit).
const MAX_GROUPS_X: u32 = 65_535;

/// A wgpu device with the raycast pipeline and buffers sized for the last retina.
pub struct GpuRetina {
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipeline: wgpu::ComputePipeline,
    adapter: String,
    /// A CPU adapter (lavapipe, SwiftShader): slower than the CPU raycaster, so `Auto` skips it.
    software: bool,
    buffers: Option<Buffers>,
}

impl std::fmt::Debug for GpuRetina {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuRetina").field("adapter", &self.adapter).finish_non_exhaustive()
    }
}

/// Device buffers for one retina size and object count.
struct Buffers {
    params: wgpu::Buffer,
    objects: wgpu::Buffer,
    /// Held for the bind group; written once per retina.
    _receptors: wgpu::Buffer,
    onv: wgpu::Buffer,
    readback: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    /// Capacity in objects.
    object_capacity: usize,
    /// The retina whose photoreceptors `receptors` holds (seed, params, count).
    retina: (u64, RetinaParams, usize),
}

impl GpuRetina {
    /// Opens the first adapter (Vulkan natively, WebGPU in wasm) and builds the pipeline;
    /// the error says why there is none.
    pub async fn new() -> Result<Self, String> {
        // Checked first: wgpu panics where there is no `navigator.gpu` to ask (Node, a worklet).
        #[cfg(target_arch = "wasm32")]
        if !wgpu::util::is_browser_webgpu_supported().await {
            return Err("no WebGPU adapter: navigator.gpu is missing or requestAdapter() gave none (a browser without WebGPU, \
                        a page that is not a secure context, or Node); the CPU raycaster (onv) still works"
                .to_string());
        }
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = if cfg!(target_arch = "wasm32") { wgpu::Backends::BROWSER_WEBGPU } else { wgpu::Backends::VULKAN };
        let instance = wgpu::Instance::new(desc);
        let adapter = instance.request_adapter(&wgpu::RequestAdapterOptions::default()).await.map_err(|e| format!("no GPU adapter: {e}"))?;
        let info = adapter.get_info();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor { label: Some("retina"), required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()), ..Default::default() })
            .await
            .map_err(|e| format!("no GPU device on {}: {e}", info.name))?;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor { label: Some("raycast.wgsl"), source: wgpu::ShaderSource::Wgsl(include_str!("raycast.wgsl").into()) });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("retina raycast"),
            layout: None,
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        Ok(Self { device, queue, pipeline, adapter: format!("{} ({:?}, {:?})", if info.name.is_empty() { "unnamed" } else { &info.name }, info.device_type, info.backend), software: info.device_type == wgpu::DeviceType::Cpu, buffers: None })
    }

    /// `new`, blocking (native only).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new_blocking() -> Result<Self, String> {
        pollster::block_on(Self::new())
    }

    /// The adapter's name, type and backend, e.g. "llvmpipe (LLVM 19.1.7, 256 bits) (Cpu, Vulkan)";
    /// browsers may withhold the name: "unnamed (Cpu, BrowserWebGpu)" for Chrome's SwiftShader.
    pub fn adapter(&self) -> &str {
        &self.adapter
    }

    /// Whether the adapter is a software rasteriser on the CPU (Mesa lavapipe, SwiftShader).
    pub fn is_software(&self) -> bool {
        self.software
    }

    /// (Re)creates the buffers when the retina or the object count outgrows them.
    fn prepare(&mut self, upload: &SceneUpload, layout: &RetinaLayout) {
        let retina = (layout.seed, layout.params, layout.len());
        let objects = upload.objects.len() / upload::OBJECT_WORDS;
        if let Some(b) = &self.buffers {
            if b.retina == retina && b.object_capacity >= objects {
                return;
            }
        }
        let storage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST;
        let buffer = |label, size: usize, usage| self.device.create_buffer(&wgpu::BufferDescriptor { label: Some(label), size: size as u64, usage, mapped_at_creation: false });
        let object_capacity = objects.next_power_of_two();
        let onv_bytes = 12 * layout.len().max(1);
        let params = buffer("params", 4 * upload::PARAMS_WORDS, wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST);
        let objects_buf = buffer("objects", 4 * upload::OBJECT_WORDS * object_capacity, storage);
        let receptors = buffer("receptors", 4 * RECEPTOR_WORDS * layout.len().max(1), storage);
        let onv = buffer("onv", onv_bytes, wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC);
        let readback = buffer("onv readback", onv_bytes, wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST);
        let entries: Vec<wgpu::BindGroupEntry> = [&params, &objects_buf, &receptors, &onv].iter().enumerate().map(|(i, b)| wgpu::BindGroupEntry { binding: i as u32, resource: b.as_entire_binding() }).collect();
        let bind_group = self.device.create_bind_group(&wgpu::BindGroupDescriptor { label: Some("retina"), layout: &self.pipeline.get_bind_group_layout(0), entries: &entries });
        self.queue.write_buffer(&receptors, 0, bytemuck::cast_slice(&receptor_words(layout)));
        self.buffers = Some(Buffers { params, objects: objects_buf, _receptors: receptors, onv, readback, bind_group, object_capacity, retina });
    }

    /// Renders the ONV (RGB interleaved, len 3 · layout.len()) of the flattened scene.
    pub async fn render(&mut self, upload: &SceneUpload, layout: &RetinaLayout) -> Result<Vec<f32>, String> {
        assert_eq!(upload.count, layout.len(), "upload and layout sizes");
        self.prepare(upload, layout);
        let b = self.buffers.as_ref().expect("prepared");
        self.queue.write_buffer(&b.params, 0, bytemuck::cast_slice(&upload.params));
        self.queue.write_buffer(&b.objects, 0, bytemuck::cast_slice(&upload.objects));
        let groups = (layout.len() as u32).div_ceil(WORKGROUP).max(1);
        let (gx, gy) = (groups.min(MAX_GROUPS_X), groups.div_ceil(MAX_GROUPS_X));
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("retina") });
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("raycast"), timestamp_writes: None });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &b.bind_group, &[]);
            pass.dispatch_workgroups(gx, gy, 1);
        }
        let bytes = 12 * layout.len() as u64;
        encoder.copy_buffer_to_buffer(&b.onv, 0, &b.readback, 0, bytes);
        self.queue.submit([encoder.finish()]);
        let slice = b.readback.slice(..bytes);
        let done = Arc::new(Mutex::new(MapState::default()));
        let signal = done.clone();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let mut state = signal.lock().unwrap();
            state.result = Some(r);
            if let Some(waker) = state.waker.take() {
                waker.wake();
            }
        });
        #[cfg(not(target_arch = "wasm32"))]
        self.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| format!("GPU poll: {e}"))?;
        MapFuture(done).await.map_err(|e| format!("GPU readback: {e}"))?;
        let out = bytemuck::cast_slice::<u8, f32>(&slice.get_mapped_range().map_err(|e| format!("GPU readback: {e:?}"))?).to_vec();
        b.readback.unmap();
        Ok(out)
    }
}

/// The `map_async` callback's result, and who waits for it.
#[derive(Default)]
struct MapState {
    result: Option<Result<(), wgpu::BufferAsyncError>>,
    waker: Option<std::task::Waker>,
}

/// Resolves when the `map_async` callback has run (the browser calls it from its event
/// loop; natively `poll` has already run it).
struct MapFuture(Arc<Mutex<MapState>>);

impl std::future::Future for MapFuture {
    type Output = Result<(), wgpu::BufferAsyncError>;
    fn poll(self: std::pin::Pin<&mut Self>, cx: &mut std::task::Context<'_>) -> std::task::Poll<Self::Output> {
        let mut state = self.0.lock().unwrap();
        match state.result.take() {
            Some(r) => std::task::Poll::Ready(r),
            None => {
                state.waker = Some(cx.waker().clone());
                std::task::Poll::Pending
            }
        }
    }
}

/// The GPU twin of `onv::render_onv`: the same inputs, the ONV (len 3 · layout.len()) back.
pub async fn render_onv_gpu(gpu: &mut GpuRetina, scene: &Scene, view: &Viewpoint, eye_to_world: &Mat3, layout: &RetinaLayout, ball: Option<usize>) -> Result<Vec<f32>, String> {
    let upload = flatten_scene(scene, view, eye_to_world, layout.len(), ball);
    gpu.render(&upload, layout).await
}

/// `render_onv_gpu`, blocking (native only).
#[cfg(not(target_arch = "wasm32"))]
pub fn render_onv_gpu_blocking(gpu: &mut GpuRetina, scene: &Scene, view: &Viewpoint, eye_to_world: &Mat3, layout: &RetinaLayout, ball: Option<usize>) -> Result<Vec<f32>, String> {
    pollster::block_on(render_onv_gpu(gpu, scene, view, eye_to_world, layout, ball))
}
