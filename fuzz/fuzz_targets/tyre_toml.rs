#![no_main]
//! `cargo fuzz run tyre_toml`: the body is `tirevib_fuzz::tyre_toml` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::tyre_toml(data));
