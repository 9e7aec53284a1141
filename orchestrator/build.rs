fn main() {
    // the FMI logger is C-variadic; stable Rust cannot define one (see csrc/logger.c)
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new().file("csrc/logger.c").compile("fmi2_logger");
}
