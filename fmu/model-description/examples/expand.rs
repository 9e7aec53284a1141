//! Print the `modelDescription.xml` a source expands to:
//! `cargo run -p fmi2-model-description --example expand -- modelDescription/cpg.toml`.

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: expand <modelDescription/model.toml>");
        std::process::exit(2);
    };
    match fmi2_model_description::source::xml(std::path::Path::new(&path)) {
        Ok(xml) => print!("{xml}"),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
