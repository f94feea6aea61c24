//! The operating-system calls of the rehearsal, through `libc` (Linux): the
//! monotonic clock, absolute-time sleeps, `SCHED_FIFO`, `mlockall` and the
//! stack pre-fault. The only module of the crate with `unsafe` code; every
//! block states why it is sound.
//!
//! None of these functions allocates: the loop calls [`now_ns`] and
//! [`sleep_until_ns`] every cycle with the counting allocator armed.
#![allow(unsafe_code)]

use std::hint::black_box;

/// Nanoseconds per second.
const NS_PER_S: u64 = 1_000_000_000;

/// `CLOCK_MONOTONIC` now, in ns since an unspecified start (boot on Linux).
/// Never goes backwards; not affected by wall-clock changes.
#[inline]
pub fn now_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable `timespec` owned by this frame;
    // CLOCK_MONOTONIC is always supported on Linux, so the call only writes
    // `ts` (it cannot fail with a valid pointer and clock id).
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    debug_assert_eq!(rc, 0, "clock_gettime(CLOCK_MONOTONIC)");
    ts.tv_sec as u64 * NS_PER_S + ts.tv_nsec as u64
}

/// Sleeps until `CLOCK_MONOTONIC` reaches `deadline_ns` (the clock of
/// [`now_ns`]): `clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)`, restarted
/// after a signal. An absolute deadline does not drift: the next cycle's
/// target does not depend on how late this one woke. Returns at once when
/// the deadline has passed.
pub fn sleep_until_ns(deadline_ns: u64) {
    let ts = libc::timespec {
        tv_sec: (deadline_ns / NS_PER_S) as libc::time_t,
        tv_nsec: (deadline_ns % NS_PER_S) as libc::c_long,
    };
    loop {
        // SAFETY: `ts` is a valid `timespec` with `tv_nsec < 1e9`; with
        // TIMER_ABSTIME the remaining-time pointer is unused and may be null.
        let rc = unsafe {
            libc::clock_nanosleep(
                libc::CLOCK_MONOTONIC,
                libc::TIMER_ABSTIME,
                &ts,
                std::ptr::null_mut(),
            )
        };
        // clock_nanosleep returns the error number (not -1/errno).
        if rc != libc::EINTR {
            return;
        }
    }
}

/// Sleeps until `spin_ns` before `deadline_ns`, then busy-waits on the
/// clock until the deadline (a "spin tail": the wake-up latency of the
/// kernel is paid before the deadline, at the price of a core spinning for
/// `spin_ns`). `spin_ns = 0` is [`sleep_until_ns`].
pub fn wait_until_ns(deadline_ns: u64, spin_ns: u64) {
    if spin_ns == 0 {
        sleep_until_ns(deadline_ns);
        return;
    }
    sleep_until_ns(deadline_ns.saturating_sub(spin_ns));
    while now_ns() < deadline_ns {
        std::hint::spin_loop();
    }
}

/// What a scheduling request of the current thread obtained.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Priority {
    /// The policy in force after the request: `"SCHED_FIFO"` or
    /// `"SCHED_OTHER"` (normal, time-shared), read back from the kernel.
    pub policy: String,
    /// The static priority in force (1–99 under `SCHED_FIFO`, 0 otherwise).
    pub priority: i32,
    /// Why `SCHED_FIFO` was not obtained (the OS error), or `None`.
    pub refused: Option<String>,
}

impl Priority {
    /// True when the thread runs under `SCHED_FIFO`.
    pub fn is_fifo(&self) -> bool {
        self.policy == "SCHED_FIFO"
    }
}

/// Asks for `SCHED_FIFO` at static priority `priority` (1–99) for the
/// calling thread (`pthread_setschedparam(pthread_self())`); `priority =
/// 0` asks for nothing (normal priority). Reads back what is in force. A
/// refusal (no `CAP_SYS_NICE`, an `RLIMIT_RTPRIO` of 0, a container
/// without real-time bandwidth) leaves the thread at normal priority and
/// is reported in [`Priority::refused`].
pub fn request_fifo(priority: i32) -> Priority {
    let refused = if priority > 0 {
        let param = libc::sched_param {
            sched_priority: priority,
        };
        // SAFETY: `pthread_self()` is the calling, live thread; `param` is a
        // valid `sched_param` read by the call only. Failure is reported
        // through the return value and changes nothing.
        let rc =
            unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_FIFO, &param) };
        (rc != 0).then(|| {
            format!(
                "pthread_setschedparam(SCHED_FIFO, {priority}) refused: {}",
                std::io::Error::from_raw_os_error(rc)
            )
        })
    } else {
        Some("not requested (--priority 0)".to_owned())
    };
    let mut policy: libc::c_int = 0;
    let mut param = libc::sched_param { sched_priority: 0 };
    // SAFETY: both out-pointers are valid, writable locals; the thread is the
    // calling one.
    let rc = unsafe { libc::pthread_getschedparam(libc::pthread_self(), &mut policy, &mut param) };
    let policy = match (rc, policy) {
        (0, libc::SCHED_FIFO) => "SCHED_FIFO",
        (0, libc::SCHED_RR) => "SCHED_RR",
        (0, libc::SCHED_OTHER) => "SCHED_OTHER",
        (0, _) => "other",
        _ => "unknown",
    };
    Priority {
        policy: policy.to_owned(),
        priority: param.sched_priority,
        refused,
    }
}

/// `mlockall(MCL_CURRENT | MCL_FUTURE)`: every page of the process, now and
/// later, is kept in RAM (no page fault of the loop waits for the disk).
///
/// # Errors
/// The OS error's message (e.g. `EPERM` without `CAP_IPC_LOCK`, `ENOMEM`
/// over `RLIMIT_MEMLOCK`).
pub fn lock_memory() -> Result<(), String> {
    // SAFETY: mlockall takes flags only and touches no memory of ours.
    let rc = unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) };
    if rc == 0 {
        Ok(())
    } else {
        Err(format!(
            "mlockall(MCL_CURRENT|MCL_FUTURE) refused: {}",
            std::io::Error::last_os_error()
        ))
    }
}

/// `munlockall()`: undoes [`lock_memory`] after the rehearsal (the rest of
/// the process does not need locked pages). Failure is ignored (there is
/// nothing locked then).
pub fn unlock_memory() {
    // SAFETY: munlockall takes no arguments and touches no memory of ours.
    let _ = unsafe { libc::munlockall() };
}

/// Writes to every page of `bytes` bytes of this thread's stack, so the
/// pages the loop will use are mapped (and, after [`lock_memory`], locked)
/// before it starts: the loop takes no page fault to grow its stack.
/// `bytes` must be well inside the thread's stack size. Safe code: a local
/// buffer of the size, written page by page through `black_box` so the
/// writes are not optimised away.
pub fn prefault_stack<const BYTES: usize>() {
    let mut buf = [0u8; BYTES];
    let page = 4096;
    let mut i = 0;
    while i < BYTES {
        buf[i] = 1;
        i += page;
    }
    black_box(&mut buf);
}

/// Involuntary context switches of the calling thread so far
/// (`getrusage(RUSAGE_THREAD).ru_nivcsw`): how often it was preempted while
/// runnable. A `SCHED_FIFO` thread is preempted only by higher real-time
/// priorities and the kernel's own per-CPU threads; under normal priority
/// every time slice another thread takes counts. Allocation-free; 0 if the
/// call fails.
pub fn involuntary_switches() -> u64 {
    // SAFETY: `rusage` is plain old data, valid when zeroed.
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: `ru` is a valid, writable `rusage`; RUSAGE_THREAD concerns
    // the calling thread only.
    let rc = unsafe { libc::getrusage(libc::RUSAGE_THREAD, &mut ru) };
    if rc == 0 { ru.ru_nivcsw as u64 } else { 0 }
}

/// CPU time the hypervisor gave to other guests ("steal", summed over all
/// CPUs, `/proc/stat`), s since boot; `None` when unreadable (not Linux,
/// or no steal accounting). On a virtual machine, steal during a run is
/// time a vCPU of ours was not running at all, whatever its priority.
pub fn steal_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let line = stat.lines().find(|l| l.starts_with("cpu "))?;
    // cpu user nice system idle iowait irq softirq steal …
    let steal: u64 = line.split_whitespace().nth(8)?.parse().ok()?;
    // SAFETY: sysconf takes a constant and touches no memory of ours.
    let hz = unsafe { libc::sysconf(libc::_SC_CLK_TCK) };
    (hz > 0).then(|| steal as f64 / hz as f64)
}

/// The host's name (`/proc/sys/kernel/hostname`), kernel release
/// (`/proc/sys/kernel/osrelease`) and CPU model (`/proc/cpuinfo`), each
/// `"unknown"` when unreadable, and the number of CPUs available.
pub fn host() -> (String, String, String, usize) {
    let read = |p: &str| {
        std::fs::read_to_string(p)
            .map(|s| s.trim().to_owned())
            .unwrap_or_else(|_| "unknown".to_owned())
    };
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".to_owned());
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    (
        read("/proc/sys/kernel/hostname"),
        read("/proc/sys/kernel/osrelease"),
        cpu,
        cpus,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clock_is_monotonic_and_an_absolute_sleep_reaches_its_deadline() {
        let a = now_ns();
        let target = a + 2_000_000;
        sleep_until_ns(target);
        let b = now_ns();
        assert!(b >= target, "woke at {b} before the deadline {target}");
        wait_until_ns(b + 100_000, 50_000);
        assert!(now_ns() >= b + 100_000);
        // a past deadline returns (no hang)
        sleep_until_ns(a);
    }

    #[test]
    fn priority_zero_requests_nothing_and_reports_it() {
        let p = request_fifo(0);
        assert!(p.refused.is_some());
        assert!(!p.is_fifo());
    }
}
