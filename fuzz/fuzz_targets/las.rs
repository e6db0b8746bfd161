//! Fuzzes the `las` reader (see `roadsight::fuzz`).
//!
//! The LAS/LAZ reader runs the third-party decoders under `catch_unwind` and turns their
//! panics on corrupt data into an error, as the released binary does; libFuzzer's hook would
//! abort before that, so it is replaced by a silent one. A panic that escapes the reader still
//! reaches libFuzzer (it aborts on any unwinding out of the target) and counts as a crash.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    static QUIET: std::sync::Once = std::sync::Once::new();
    QUIET.call_once(|| std::panic::set_hook(Box::new(|_| {})));
    let _ = roadsight::fuzz::read_bytes("las", data);
});
