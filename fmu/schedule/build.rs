fn main() {
    let xml = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/schedule.toml");
    fmi2_model_description::codegen::build_script(&xml, "model_description.rs");
}
