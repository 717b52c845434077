//! Fixed chunks of independent work spread over threads (native) or run in turn (wasm).
//!
//! Data synthesis splits its samples into chunks whose random streams depend only on the
//! chunk index, so the result depends on the chunking, never on the thread count.

use crate::error::SimResult;

/// Runs `run(k)` for every chunk `k < chunks` on `threads` threads (clamped to 1..=64) and
/// returns the results in chunk order; the first error wins. With `progress`, prints
/// "`label`: done/total (%) rate/s" to stderr as chunks finish, counting `per_chunk` samples
/// a chunk (capped at `total`).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_chunks<T: Send>(chunks: usize, threads: usize, progress: Option<(&str, usize, usize)>, run: &(dyn Fn(usize) -> SimResult<T> + Sync)) -> SimResult<Vec<T>> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<SimResult<T>>>> = Mutex::new((0..chunks).map(|_| None).collect());
    let start = std::time::Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, 64).min(chunks.max(1)) {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                if k >= chunks {
                    break;
                }
                let r = run(k);
                slots.lock().expect("no panics")[k] = Some(r);
                let finished = done.fetch_add(1, Ordering::SeqCst) + 1;
                if let Some((label, per_chunk, total)) = progress {
                    let samples = (finished * per_chunk).min(total);
                    let rate = samples as f64 / start.elapsed().as_secs_f64();
                    eprint!("\r{label}: {samples}/{total} samples ({:.0}%), {rate:.0}/s   ", 100.0 * samples as f64 / total as f64);
                }
            });
        }
    });
    if progress.is_some() {
        eprintln!();
    }
    slots.into_inner().expect("no panics").into_iter().map(|s| s.expect("every chunk ran")).collect()
}

/// wasm: the chunks one after another on the calling thread.
#[cfg(target_arch = "wasm32")]
pub fn run_chunks<T: Send>(chunks: usize, _threads: usize, _progress: Option<(&str, usize, usize)>, run: &(dyn Fn(usize) -> SimResult<T> + Sync)) -> SimResult<Vec<T>> {
    (0..chunks).map(run).collect()
}
