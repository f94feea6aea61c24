//! A `#![no_std]` + `alloc` program that builds and steps the paper's
//! controller ([`scenario`]) with control and nn at `default-features =
//! false`. Its own `#[panic_handler]` and `#[global_allocator]` (a bump
//! allocator over a static array) would clash with std's, so it links only
//! if nothing in control, nn, lanes or their dependencies pulls in std.
//!
//! Output (stdout), for tests/tests/nostd.rs to compare with the std build:
//! one line per step, `k τ_1 τ_2` with the torques as the 16 hex digits of
//! their f64 bits, then `W` and the final weights `Ŵ` (column-major) the
//! same way, then `allocations-in-steps 0`. Exit status 0; 1 with a message
//! on stderr if the build or a step fails or a step allocated.

#![no_std]
#![no_main]

extern crate alloc;

mod rt;
mod scenario;

use core::fmt::Write;

use control::Controller;

/// Writes the run to stdout; the allocations made by the steps into `allocs`.
fn report(out: &mut rt::Out, allocs: &mut usize) -> Result<(), &'static str> {
    let mut ctrl = scenario::controller().map_err(|_| "building the controller failed")?;
    let before = rt::allocations();
    let mut fmt_err = false;
    scenario::run(&mut ctrl, |k, tau| {
        fmt_err |= writeln!(
            out,
            "{k} {:016x} {:016x}",
            tau[0].to_bits(),
            tau[1].to_bits()
        )
        .is_err();
    })
    .map_err(|_| "a step failed")?;
    *allocs = rt::allocations() - before;
    fmt_err |= write!(out, "W").is_err();
    for w in ctrl.adaptive_state() {
        fmt_err |= write!(out, " {:016x}", w.to_bits()).is_err();
    }
    fmt_err |= writeln!(out, "\nallocations-in-steps {allocs}").is_err();
    if fmt_err {
        return Err("writing stdout failed");
    }
    Ok(())
}

/// The program: [`report`], then the exit status.
fn program() -> i32 {
    let mut out = rt::Out::stdout();
    let mut allocs = 0;
    let result = report(&mut out, &mut allocs);
    let flushed = out.flush();
    let mut err = rt::Out::stderr();
    match (result, flushed) {
        (Err(e), _) => {
            let _ = writeln!(err, "nostd-consumer: {e}");
            1
        }
        (Ok(()), false) => {
            let _ = writeln!(err, "nostd-consumer: writing stdout failed");
            1
        }
        (Ok(()), true) if allocs != 0 => {
            let _ = writeln!(err, "nostd-consumer: the steps made {allocs} allocations");
            1
        }
        (Ok(()), true) => 0,
    }
}
