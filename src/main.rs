fn main() {
    std::process::exit(specmend::cli::run());
}
