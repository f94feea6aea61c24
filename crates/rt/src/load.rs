//! The parallel CPU load of a rehearsal: `N` busy threads of this process,
//! at normal priority, each sweeping an 8 MiB buffer (read-modify-write, one
//! cache line per step) between integer hash rounds, so they compete for the
//! cores and evict the controller's data from the shared caches.
//!
//! They are threads, not a child process, on purpose: they end with the
//! process whatever happens (an error, a panic, Ctrl-C, a kill), so a
//! rehearsal never leaves a load behind. [`Load`] stops and joins them when
//! it is dropped (the normal end and every error path).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::thread::JoinHandle;

/// Bytes each load thread sweeps.
pub const LOAD_BUFFER_BYTES: usize = 8 << 20;

/// Running load threads; dropping it stops them (stop flag) and joins them.
#[derive(Debug)]
pub struct Load {
    stop: Arc<AtomicBool>,
    work: Arc<AtomicU64>,
    threads: Vec<JoinHandle<()>>,
}

impl Load {
    /// Starts `n` busy threads (none for `n = 0`). They are spawned from the
    /// calling thread, whose scheduling policy they inherit: call it from a
    /// normal-priority thread.
    ///
    /// # Errors
    /// The OS error if a thread cannot be spawned (those already started
    /// are stopped).
    pub fn start(n: usize) -> std::io::Result<Self> {
        let mut load = Self {
            stop: Arc::new(AtomicBool::new(false)),
            work: Arc::new(AtomicU64::new(0)),
            threads: Vec::with_capacity(n),
        };
        for i in 0..n {
            let (stop, work) = (load.stop.clone(), load.work.clone());
            let h = std::thread::Builder::new()
                .name(format!("rt-load-{i}"))
                .spawn(move || busy(&stop, &work))?;
            load.threads.push(h);
        }
        Ok(load)
    }

    /// Number of load threads.
    pub fn threads(&self) -> usize {
        self.threads.len()
    }

    /// Buffer sweeps completed so far by all load threads (evidence that
    /// the load ran).
    pub fn sweeps(&self) -> u64 {
        self.work.load(Ordering::Relaxed)
    }

    /// Stops and joins the threads; returns the sweeps they completed.
    pub fn stop(mut self) -> u64 {
        self.halt();
        self.sweeps()
    }

    fn halt(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        for h in self.threads.drain(..) {
            let _ = h.join();
        }
    }
}

impl Drop for Load {
    fn drop(&mut self) {
        self.halt();
    }
}

/// One load thread: sweeps its buffer (one cache line per step, a hash
/// round in between) until `stop`.
fn busy(stop: &AtomicBool, work: &AtomicU64) {
    let mut buf = vec![1u64; LOAD_BUFFER_BYTES / 8];
    let mut h = 0x9e37_79b9_7f4a_7c15u64;
    while !stop.load(Ordering::Relaxed) {
        for i in (0..buf.len()).step_by(8) {
            h = (h ^ buf[i])
                .wrapping_mul(0xff51_afd7_ed55_8ccd)
                .rotate_left(31);
            buf[i] = h;
            if i % (1 << 14) == 0 && stop.load(Ordering::Relaxed) {
                break;
            }
        }
        work.fetch_add(1, Ordering::Relaxed);
    }
    std::hint::black_box(h);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn load_threads_run_and_stop_when_dropped() {
        let load = Load::start(2).unwrap();
        assert_eq!(load.threads(), 2);
        let t = std::time::Instant::now();
        // wait (bounded) for evidence of work; a 2-core machine may be busy
        while load.sweeps() == 0 && t.elapsed().as_secs() < 60 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        assert!(load.sweeps() > 0);
        let done = load.stop();
        assert!(done > 0);
        assert_eq!(Load::start(0).unwrap().threads(), 0);
    }
}
