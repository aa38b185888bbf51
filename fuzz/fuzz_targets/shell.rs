#![no_main]
//! `cargo fuzz run shell`: the body is `tirevib_fuzz::shell` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::shell(data));
