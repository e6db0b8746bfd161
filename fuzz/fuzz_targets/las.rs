//! Fuzzes the `las` reader (see `roadsight::fuzz`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadsight::fuzz::read_bytes("las", data);
});
