//! The committed parameter sets (`params/cpg`, `params/body`) are valid and name only real
//! parameters within their bounds; `default.ssv` holds exactly the XML start values (rewrite it
//! with `cargo xtask default-params`).

use fmi2_model_description::Causality;
use orchestrator::ssv::ParameterSet;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

#[test]
fn cpg_parameter_sets_match_the_model_description() {
    let md = fmi2_model_description::read(&root().join("modelDescription/cpg.xml")).unwrap();
    let default = ParameterSet::read(&root().join("params/cpg/default.ssv")).unwrap();
    assert_eq!(
        default,
        ParameterSet::defaults_of(&md, "default"),
        "params/cpg/default.ssv is stale"
    );
    sets_name_real_parameters_in_bounds(&md, "params/cpg");
}

#[test]
fn body_parameter_sets_match_the_model_description() {
    let md = fmi2_model_description::read(&root().join("modelDescription/body.xml")).unwrap();
    sets_name_real_parameters_in_bounds(&md, "params/body");
}

fn sets_name_real_parameters_in_bounds(md: &fmi2_model_description::ModelDescription, dir: &str) {
    let mut checked = 0;
    for entry in std::fs::read_dir(root().join(dir)).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "ssv") {
            let set = ParameterSet::read(&path).unwrap();
            checked += 1;
            for (name, value) in &set.values {
                let v = md
                    .variable(name)
                    .unwrap_or_else(|| panic!("{}: unknown parameter {name}", path.display()));
                assert_eq!(
                    v.causality,
                    Causality::Parameter,
                    "{}: {name} is not a parameter",
                    path.display()
                );
                let (lo, hi) = (v.min().unwrap_or(f64::NEG_INFINITY), v.max().unwrap_or(f64::INFINITY));
                assert!(
                    (lo..=hi).contains(value),
                    "{}: {name} = {value} outside [{lo}, {hi}]",
                    path.display()
                );
            }
        }
    }
    assert!(checked > 0, "no parameter sets in {dir}");
}
