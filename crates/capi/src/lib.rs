#![doc = include_str!("../README.md")]

pub mod ffi;
pub mod handle;
pub mod status;

pub use ffi::*;
pub use handle::NbController;
pub use status::{NB_MESSAGE_CAPACITY, NbStatus, last_message_string};
