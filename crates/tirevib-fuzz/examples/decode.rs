//! Run one fuzz target on one input file and print what it decodes (tyre file, settings,
//! each call's outcome): `cargo run --release -p tirevib-fuzz --example decode -- TARGET FILE`.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [target, file] = &args[..] else {
        eprintln!(
            "usage: decode TARGET FILE (targets: {:?})",
            tirevib_fuzz::TARGETS.iter().map(|t| t.0).collect::<Vec<_>>()
        );
        std::process::exit(2);
    };
    let f = tirevib_fuzz::target(target).unwrap_or_else(|| {
        eprintln!("unknown target {target}");
        std::process::exit(2)
    });
    let data = std::fs::read(file).unwrap_or_else(|e| {
        eprintln!("{file}: {e}");
        std::process::exit(2)
    });
    tirevib_fuzz::set_trace(true);
    f(&data);
    eprintln!("ended cleanly");
}
