//! The contract's start values of the body's parameters (`modelDescription/body.toml`) as
//! constants, so that the model's own defaults are written there once.

use std::path::Path;

fn main() {
    let contract = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../modelDescription/body.toml");
    println!("cargo:rerun-if-changed={}", contract.display());
    let md = fmi2_model_description::source::read(&contract).unwrap_or_else(|e| panic!("{e}"));
    let code = fmi2_model_description::codegen::start_constants(&md);
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo");
    std::fs::write(Path::new(&out_dir).join("contract.rs"), code).expect("write the start values");
}
