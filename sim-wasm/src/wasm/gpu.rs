//! wasm-bindgen glue for the GPU retina (feature `gpu`): ONVs rendered by a WebGPU compute
//! pass, answered as Promises. The synchronous CPU `onv` stays the default; these reject with
//! an `Error` (never panic) where the browser gives no WebGPU adapter, and the caller falls
//! back to `onv` — nothing falls back silently, so a caller always knows which path it got.

use js_sys::{Float32Array, Promise};
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::future_to_promise;

use super::simulation::{js_error, Simulation};

#[wasm_bindgen]
impl Simulation {
    /// Promise of the WebGPU adapter's name ("name (type, backend)"), opening the device on
    /// first use; rejects with why there is none (no `navigator.gpu`, no adapter, no device).
    #[wasm_bindgen(unchecked_return_type = "Promise<string>")]
    pub fn gpu_adapter(&self) -> Promise {
        let slot = self.core.gpu_slot();
        future_to_promise(async move { slot.adapter().await.map(JsValue::from).map_err(|why| JsError::new(&why).into()) })
    }

    /// Promise of `eye`'s Optic Nerve Vector rendered on the GPU: a Float32Array laid out as
    /// `onv` (RGB per photoreceptor, ring-major), within 1e-3 of it per value. The scene is
    /// taken at the call: stepping before the promise settles does not change the answer.
    /// Rejects with an `Error` on a bad eye name or without a WebGPU adapter. Calls may
    /// overlap (e.g. `Promise.all` over both eyes); they share one device, one at a time.
    #[wasm_bindgen(unchecked_return_type = "Promise<Float32Array>")]
    pub fn onv_gpu(&mut self, eye: &str) -> Promise {
        let (upload, layout, slot) = match self.core.gpu_upload(eye) {
            Ok(inputs) => inputs,
            Err(e) => return Promise::reject(&js_error(e).into()),
        };
        future_to_promise(async move {
            let onv = slot.render(&upload, &layout).await.map_err(|why| JsError::new(&why))?;
            Ok(Float32Array::from(onv.as_slice()).into())
        })
    }
}
