#![no_main]
//! `cargo fuzz run rolling`: the body is `tirevib_fuzz::rolling` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::rolling(data));
