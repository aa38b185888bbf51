#![no_main]
//! `cargo fuzz run uff`: the body is `tirevib_fuzz::uff` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::uff(data));
