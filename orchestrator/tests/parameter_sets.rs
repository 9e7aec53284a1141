//! The committed parameter sets (`params/cpg`, `params/body`) are valid and name only real
//! parameters within their bounds; each FMU's `default.ssv` holds exactly the XML start values
//! (rewrite them with `cargo xtask default-params`).

use fmi2_model_description::Causality;
use orchestrator::ssv::ParameterSet;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// `params/<fmu>/default.ssv` holds exactly the start values of `modelDescription/<fmu>.toml`.
fn default_set_is_fresh(md: &fmi2_model_description::ModelDescription, fmu: &str) {
    let default = ParameterSet::read(&root().join(format!("params/{fmu}/default.ssv"))).unwrap();
    assert_eq!(
        default,
        ParameterSet::defaults_of(md, "default"),
        "params/{fmu}/default.ssv is stale: cargo xtask default-params"
    );
}

#[test]
fn cpg_parameter_sets_match_the_model_description() {
    let md = fmi2_model_description::source::read(&root().join("modelDescription/cpg.toml")).unwrap();
    default_set_is_fresh(&md, "cpg");
    sets_name_real_parameters_in_bounds(&md, "params/cpg");
}

#[test]
fn body_parameter_sets_match_the_model_description() {
    let md = fmi2_model_description::source::read(&root().join("modelDescription/body.toml")).unwrap();
    default_set_is_fresh(&md, "body");
    sets_name_real_parameters_in_bounds(&md, "params/body");
}

#[test]
fn the_integrator_test_fmus_default_set_is_fresh() {
    let md = fmi2_model_description::source::read(&root().join("modelDescription/integrator.toml")).unwrap();
    default_set_is_fresh(&md, "integrator");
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
