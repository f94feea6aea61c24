//! The error codes of the C ABI ([`NbStatus`]), the thread-local message of
//! [`crate::nb_last_error`], and [`guard`], the `catch_unwind` wrapper every
//! entry point runs its body in.
//!
//! The message lives in a fixed, NUL-terminated per-thread buffer of
//! [`NB_MESSAGE_CAPACITY`] bytes written through [`std::fmt::Write`]: recording
//! a step's error allocates nothing, so a refused sample in a 1 kHz loop stays
//! allocation-free. A message longer than the buffer is cut at a UTF-8
//! character boundary and ends in `…`.

use std::cell::RefCell;
use std::fmt::{self, Write as _};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Outcome of every fallible C function. `NB_STATUS_OK` is 0; every other
/// value is an error whose message `nb_last_error()` returns on the
/// calling thread. The numeric values are part of the ABI and never change.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NbStatus {
    /// Success.
    Ok = 0,
    /// A required pointer argument was NULL (the message names it).
    NullPointer = 1,
    /// A length argument does not match the controller (`n` ≠ the number of
    /// joints, or a weight buffer ≠ `nb_controller_weights_len`).
    Length = 2,
    /// An input (position, velocity, reference, weight) is NaN or ±∞, or the
    /// torque came out non-finite; the message names the quantity and joint.
    NonFinite = 3,
    /// A joint is at or past its barrier, `|q_i − c_i| ≥ k_a,i` (for the
    /// log-BLF law: its error barrier); no torque was written.
    Barrier = 4,
    /// The desired position is at or past the barrier, `|q_d,i − c_i| ≥ k_a,i`.
    ReferenceOutsideBarrier = 5,
    /// An argument is out of its range (e.g. `dt` negative or not finite).
    InvalidArgument = 6,
    /// `nb_controller_adapt` without a successful step since create, reset
    /// or the last refused step: there is no held sample `S(Z)`, `z` to adapt with.
    NoSample = 7,
    /// A string argument is not valid UTF-8.
    Utf8 = 8,
    /// The scenario could not be read, parsed or validated (the message is
    /// the scenario error, naming the file, key, line and value).
    Scenario = 9,
    /// The controller could not be built from the validated scenario.
    Config = 10,
    /// A Rust panic was caught at the boundary (a bug: please report it).
    /// The controller it happened in is poisoned: every later call on it
    /// returns this code; destroy it.
    Panic = 11,
}

impl NbStatus {
    /// The C spelling of the code, e.g. `"NB_STATUS_BARRIER"`.
    pub const fn name(self) -> &'static str {
        match self {
            NbStatus::Ok => "NB_STATUS_OK",
            NbStatus::NullPointer => "NB_STATUS_NULL_POINTER",
            NbStatus::Length => "NB_STATUS_LENGTH",
            NbStatus::NonFinite => "NB_STATUS_NON_FINITE",
            NbStatus::Barrier => "NB_STATUS_BARRIER",
            NbStatus::ReferenceOutsideBarrier => "NB_STATUS_REFERENCE_OUTSIDE_BARRIER",
            NbStatus::InvalidArgument => "NB_STATUS_INVALID_ARGUMENT",
            NbStatus::NoSample => "NB_STATUS_NO_SAMPLE",
            NbStatus::Utf8 => "NB_STATUS_UTF8",
            NbStatus::Scenario => "NB_STATUS_SCENARIO",
            NbStatus::Config => "NB_STATUS_CONFIG",
            NbStatus::Panic => "NB_STATUS_PANIC",
        }
    }

    /// The same name, NUL-terminated, for [`crate::nb_status_name`].
    pub(crate) const fn c_name(self) -> &'static std::ffi::CStr {
        match self {
            NbStatus::Ok => c"NB_STATUS_OK",
            NbStatus::NullPointer => c"NB_STATUS_NULL_POINTER",
            NbStatus::Length => c"NB_STATUS_LENGTH",
            NbStatus::NonFinite => c"NB_STATUS_NON_FINITE",
            NbStatus::Barrier => c"NB_STATUS_BARRIER",
            NbStatus::ReferenceOutsideBarrier => c"NB_STATUS_REFERENCE_OUTSIDE_BARRIER",
            NbStatus::InvalidArgument => c"NB_STATUS_INVALID_ARGUMENT",
            NbStatus::NoSample => c"NB_STATUS_NO_SAMPLE",
            NbStatus::Utf8 => c"NB_STATUS_UTF8",
            NbStatus::Scenario => c"NB_STATUS_SCENARIO",
            NbStatus::Config => c"NB_STATUS_CONFIG",
            NbStatus::Panic => c"NB_STATUS_PANIC",
        }
    }
}

/// Bytes of the per-thread message buffer, including the terminating NUL.
pub const NB_MESSAGE_CAPACITY: usize = 1024;

/// A NUL-terminated message of at most `NB_MESSAGE_CAPACITY − 1` bytes.
struct Message {
    buf: [u8; NB_MESSAGE_CAPACITY],
    len: usize,
    truncated: bool,
}

impl Message {
    const fn new() -> Self {
        Self {
            buf: [0; NB_MESSAGE_CAPACITY],
            len: 0,
            truncated: false,
        }
    }

    fn clear(&mut self) {
        self.len = 0;
        self.truncated = false;
        self.buf[0] = 0;
    }

    /// Room for text, keeping one byte for the NUL and three for `…`.
    const ROOM: usize = NB_MESSAGE_CAPACITY - 1 - '…'.len_utf8();

    fn finish(&mut self) {
        if self.truncated {
            let dots = '…'.len_utf8();
            let mut tmp = [0u8; 4];
            '…'.encode_utf8(&mut tmp);
            self.buf[self.len..self.len + dots].copy_from_slice(&tmp[..dots]);
            self.len += dots;
        }
        self.buf[self.len] = 0;
    }
}

impl fmt::Write for Message {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        if self.truncated {
            return Ok(());
        }
        let room = Self::ROOM - self.len;
        if s.len() <= room {
            self.buf[self.len..self.len + s.len()].copy_from_slice(s.as_bytes());
            self.len += s.len();
        } else {
            let mut cut = room;
            while !s.is_char_boundary(cut) {
                cut -= 1;
            }
            self.buf[self.len..self.len + cut].copy_from_slice(&s.as_bytes()[..cut]);
            self.len += cut;
            self.truncated = true;
        }
        Ok(())
    }
}

thread_local! {
    /// The calling thread's last error message. Const-initialised and
    /// without `Drop`: touching it never allocates.
    static LAST: RefCell<Message> = const { RefCell::new(Message::new()) };
}

/// Records `status` with the message `args` on this thread and returns
/// `status` (no allocation).
pub(crate) fn fail(status: NbStatus, args: fmt::Arguments<'_>) -> NbStatus {
    let _ = LAST.try_with(|m| {
        if let Ok(mut m) = m.try_borrow_mut() {
            m.clear();
            let _ = write!(m, "{}: ", status.name());
            let _ = m.write_fmt(args);
            m.finish();
        }
    });
    status
}

/// Pointer to this thread's NUL-terminated last message (`""` if none): valid
/// until the next failing call on this thread, or the thread's end.
pub(crate) fn last_message() -> *const std::ffi::c_char {
    LAST.try_with(|m| m.as_ptr().cast_const())
        .map_or(c"".as_ptr(), |m: *const Message| {
            // SAFETY: `m` points at this thread's live `Message` (the
            // thread-local outlives this call); only the address of its
            // buffer is taken, no reference is formed across a borrow.
            unsafe { std::ptr::addr_of!((*m).buf) }.cast()
        })
}

/// The text of this thread's last message (for the Rust tests).
pub fn last_message_string() -> String {
    LAST.with(|m| {
        let m = m.borrow();
        String::from_utf8_lossy(&m.buf[..m.len]).into_owned()
    })
}

/// Runs `body`, turning a panic into [`NbStatus::Panic`] with the panic's
/// message (every `extern "C"` function's body runs in here, so no unwind
/// crosses the boundary). `on_panic` runs after a caught panic (e.g. to
/// poison the controller).
pub(crate) fn guard(body: impl FnOnce() -> NbStatus, on_panic: impl FnOnce()) -> NbStatus {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(s) => s,
        Err(payload) => {
            on_panic();
            let text = payload
                .downcast_ref::<&str>()
                .copied()
                .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
                .unwrap_or("(no message)");
            fail(
                NbStatus::Panic,
                format_args!("a panic was caught at the C boundary: {text}"),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_caught_panic_is_the_panic_code_with_its_message() {
        let mut poisoned = false;
        let s = guard(|| panic!("boom at joint 3"), || poisoned = true);
        assert_eq!(s, NbStatus::Panic);
        assert!(poisoned);
        let m = last_message_string();
        assert!(m.starts_with("NB_STATUS_PANIC: "), "{m}");
        assert!(m.contains("boom at joint 3"), "{m}");
    }

    #[test]
    fn a_long_message_is_cut_at_a_character_boundary() {
        // 'é' is two bytes: an odd budget forces a cut inside one.
        let long = "é".repeat(NB_MESSAGE_CAPACITY);
        fail(NbStatus::Scenario, format_args!("{long}"));
        let m = last_message_string();
        assert!(m.len() < NB_MESSAGE_CAPACITY, "{} bytes", m.len());
        assert!(m.ends_with('…'), "ends with an ellipsis");
        assert!(m.starts_with("NB_STATUS_SCENARIO: é"));
        // The C string is NUL-terminated right after the text.
        let c = unsafe_free_c_message();
        assert_eq!(c, m);
    }

    /// The NUL-terminated message behind `last_message()`, read as C would.
    fn unsafe_free_c_message() -> String {
        let p = last_message();
        // SAFETY: `last_message` returns this thread's NUL-terminated buffer.
        unsafe { std::ffi::CStr::from_ptr(p) }
            .to_string_lossy()
            .into_owned()
    }

    #[test]
    fn every_code_has_its_c_name() {
        for s in [
            NbStatus::Ok,
            NbStatus::NullPointer,
            NbStatus::Length,
            NbStatus::NonFinite,
            NbStatus::Barrier,
            NbStatus::ReferenceOutsideBarrier,
            NbStatus::InvalidArgument,
            NbStatus::NoSample,
            NbStatus::Utf8,
            NbStatus::Scenario,
            NbStatus::Config,
            NbStatus::Panic,
        ] {
            assert_eq!(s.c_name().to_str(), Ok(s.name()));
            let p = crate::nb_status_name(s as i32);
            // SAFETY: a static NUL-terminated string.
            assert_eq!(unsafe { std::ffi::CStr::from_ptr(p) }, s.c_name());
        }
    }
}
