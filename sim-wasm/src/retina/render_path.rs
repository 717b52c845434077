//! `RenderPath`: the user's choice of raycaster for the ONVs. The rule that `Auto` follows is
//! in `retina::gpu::choice` (feature `gpu`); without that feature the CPU always renders.

/// Which raycaster renders the ONVs (`retina::gpu::choice` has the rule).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RenderPath {
    /// The GPU for retinas of ≥ 20,000 photoreceptors when the `gpu` feature is compiled and
    /// a hardware adapter exists (native: Vulkan), else the CPU.
    #[default]
    Auto,
    /// Always the CPU raycaster (the reference).
    Cpu,
    /// Always the GPU; an error when there is none or the `gpu` feature is not compiled.
    Gpu,
}
