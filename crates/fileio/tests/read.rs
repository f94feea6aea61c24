//! Through the public API: the bounded read refuses a regular file over the
//! limit from its size and reads one at the limit; buffer sizes overflow into
//! an error. (The unit tests in `read.rs` cover what is refused unopened — a
//! FIFO, `/dev/zero`, a directory, a symlink to a device —, a procfs file
//! bounded at `limit + 1` bytes, and the messages.)

use neurobarrier_fileio::read::{InputError, buffer_bytes, read_to_string_limited};

#[test]
fn a_regular_file_over_the_limit_is_refused_with_its_size() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("big.txt");
    std::fs::write(&p, vec![b'a'; 4097]).unwrap();
    let e = read_to_string_limited(&p, 4096).unwrap_err();
    assert!(
        matches!(
            e,
            InputError::TooLarge {
                size: Some(4097),
                limit: 4096,
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(read_to_string_limited(&p, 4097).unwrap().len(), 4097);
}

#[test]
fn buffer_bytes_is_the_product_or_a_typed_refusal() {
    // 1000 states × 7 joints × 4 vectors × 8 bytes = 224 000 bytes.
    assert_eq!(
        buffer_bytes("states", &[1000, 7, 4], 8, 1 << 30).unwrap(),
        224_000
    );
    let e = buffer_bytes("states", &[1 << 40, 1 << 30], 8, u64::MAX).unwrap_err();
    assert!(
        matches!(e, InputError::TooMuchMemory { bytes: None, .. }),
        "{e}"
    );
}
