//! Fuzzes the `traffic` reader (see `roadsight::fuzz`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = roadsight::fuzz::read_bytes("traffic", data);
});
