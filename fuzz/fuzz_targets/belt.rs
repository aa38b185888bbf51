#![no_main]
//! `cargo fuzz run belt`: the body is `tirevib_fuzz::belt` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::belt(data));
