#![no_main]
//! `cargo fuzz run identify_csv`: the body is `tirevib_fuzz::identify_csv` (crates/tirevib-fuzz).
libfuzzer_sys::fuzz_target!(|data: &[u8]| tirevib_fuzz::identify_csv(data));
