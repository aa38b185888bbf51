fn main() {
    std::process::exit(tirevib::cli::main());
}
