#![no_main]
//! `cargo fuzz run ring`: the body is `tirevib_fuzz::ring` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::ring(data));
