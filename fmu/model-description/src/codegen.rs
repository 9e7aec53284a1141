//! Rust code generated from a model description, for an FMU crate's `build.rs`.
//!
//! The output defines, inside the including module:
//! - `pub static MODEL: fmi2_export::ModelInfo` (identifier, GUID, log categories, variables);
//! - `pub mod vr { pub const R_HIP1_FLEX_EXCITATION: u32 = ..; .. }`, one constant per variable,
//!   its name the structured name upper-cased with `.` → `_`.
//!
//! A renamed or removed variable therefore breaks the build of the code that uses it.

use crate::{DescriptionError, ModelDescription};
use std::collections::HashSet;
use std::fmt::Write;
use std::path::Path;

/// The constant name for a structured variable name: `r.hip1.flex.rg` → `R_HIP1_FLEX_RG`.
pub fn const_name(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_uppercase()
            } else {
                '_'
            }
        })
        .collect();
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

/// A Rust literal of `x` that compiles to the same f64 (the infinities by name).
pub fn f64_literal(x: f64) -> String {
    if x == f64::INFINITY {
        "f64::INFINITY".into()
    } else if x == f64::NEG_INFINITY {
        "f64::NEG_INFINITY".into()
    } else {
        // `{:?}` round-trips every f64 exactly
        format!("{x:?}")
    }
}

/// Generate the Rust source for a validated model description.
pub fn generate(md: &ModelDescription) -> Result<String, DescriptionError> {
    md.validate()?;
    let cs = md.co_simulation.as_ref().expect("validated");
    let mut out = String::new();
    let w = &mut out;
    writeln!(
        w,
        "// @generated from modelDescription by fmi2-model-description; do not edit."
    )
    .unwrap();
    writeln!(
        w,
        "pub static MODEL: fmi2_export::ModelInfo = fmi2_export::ModelInfo {{"
    )
    .unwrap();
    writeln!(w, "    model_identifier: {:?},", cs.model_identifier).unwrap();
    writeln!(w, "    guid: {:?},", md.guid).unwrap();
    writeln!(w, "    log_categories: &{:?},", md.log_category_names()).unwrap();
    writeln!(
        w,
        "    model_description: include_str!(concat!(env!(\"OUT_DIR\"), \"/modelDescription.xml\")),"
    )
    .unwrap();
    writeln!(
        w,
        "    model_description3: include_str!(concat!(env!(\"OUT_DIR\"), \"/modelDescription3.xml\")),"
    )
    .unwrap();
    writeln!(w, "    variables: &[").unwrap();
    for v in md.variables() {
        let ty = v.base_type().expect("validated");
        writeln!(
            w,
            "        fmi2_export::Variable {{ name: {:?}, vr: {}, base_type: fmi2_export::BaseType::{:?}, \
             causality: fmi2_export::Causality::{:?}, variability: fmi2_export::Variability::{:?}, \
             start: {}, min: {}, max: {} }},",
            v.name,
            v.value_reference,
            ty,
            v.causality,
            v.variability,
            f64_literal(v.start().unwrap_or(0.0)),
            f64_literal(v.min().unwrap_or(f64::NEG_INFINITY)),
            f64_literal(v.max().unwrap_or(f64::INFINITY)),
        )
        .unwrap();
    }
    writeln!(w, "    ],").unwrap();
    writeln!(w, "}};").unwrap();
    writeln!(w, "/// Value references, one per variable of the model description.").unwrap();
    writeln!(w, "#[allow(dead_code)]").unwrap();
    writeln!(w, "pub mod vr {{").unwrap();
    let mut seen = HashSet::new();
    for v in md.variables() {
        let c = const_name(&v.name);
        if !seen.insert(c.clone()) {
            return Err(DescriptionError(format!(
                "variable {:?}: constant name {c} collides with another variable's",
                v.name
            )));
        }
        writeln!(w, "    /// `{}`", v.name).unwrap();
        writeln!(w, "    pub const {c}: u32 = {};", v.value_reference).unwrap();
    }
    writeln!(w, "}}").unwrap();
    Ok(out)
}

/// The start value of every parameter as a Rust constant (`pub const HARNESS_STIFFNESS: f64 =
/// 2000.0;`, a Boolean as `bool`, an Integer or enumeration as `i64`), for a plain-Rust model
/// crate whose own defaults must be the contract's.
pub fn start_constants(md: &ModelDescription) -> String {
    let mut out = String::from("// @generated from modelDescription by fmi2-model-description; do not edit.\n");
    for v in md
        .variables()
        .iter()
        .filter(|v| v.causality == crate::Causality::Parameter)
    {
        let Some(start) = v.start() else { continue };
        let (ty, value) = match v.base_type() {
            Some(crate::BaseType::Boolean) => ("bool", (start != 0.0).to_string()),
            Some(crate::BaseType::Integer) => ("i64", format!("{}", start as i64)),
            _ => ("f64", f64_literal(start)),
        };
        let what = v.description.as_deref().unwrap_or("");
        writeln!(
            out,
            "/// `{}`: {}\npub const {}: {ty} = {value};",
            v.name,
            what.replace('`', "'"),
            const_name(&v.name)
        )
        .unwrap();
    }
    out
}

/// The generated constant's path (`vr::R_HIP1_FLEX_RG`) of a variable a model's own generated
/// tables need; a build error naming the file and the variable when the XML lacks it.
pub fn vr_path(md: &ModelDescription, xml: &Path, name: &str) -> String {
    match md.variable(name) {
        Some(_) => format!("vr::{}", const_name(name)),
        None => panic!("{}: the model needs a variable {name:?}", xml.display()),
    }
}

/// For `build.rs`: expand the model's source (`modelDescription/<model>.toml`), write the
/// generated code to `$OUT_DIR/<out_name>` and the XML to `$OUT_DIR/modelDescription.xml`, tell
/// cargo to rerun when the source changes, and hand back the description for the crate's own
/// tables. Panics with the description error (a build error is the right outcome for a broken
/// contract).
pub fn build_script(source: &Path, out_name: &str) -> ModelDescription {
    println!("cargo:rerun-if-changed={}", source.display());
    let xml = crate::source::xml(source).unwrap_or_else(|e| panic!("{e}"));
    let md = crate::parse(&xml).unwrap_or_else(|e| panic!("{}: {e}", source.display()));
    let code = generate(&md).unwrap_or_else(|e| panic!("{}: {e}", source.display()));
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo");
    std::fs::write(Path::new(&out_dir).join(out_name), code).expect("write generated code");
    std::fs::write(Path::new(&out_dir).join("modelDescription.xml"), xml).expect("write the XML");
    let xml3 = crate::source::xml3(source).unwrap_or_else(|e| panic!("{e}"));
    std::fs::write(Path::new(&out_dir).join("modelDescription3.xml"), xml3).expect("write the FMI 3.0 XML");
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="a.b" valueReference="0" causality="input"><Real start="1.5" min="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn generates_constants_and_table() {
        let md = crate::parse(XML).unwrap();
        let code = generate(&md).unwrap();
        assert!(code.contains("pub const A_B: u32 = 0;"));
        assert!(code.contains("pub const Y: u32 = 1;"));
        assert!(code.contains("start: 1.5, min: 0.0, max: f64::INFINITY"));
    }

    #[test]
    fn rejects_value_reference_not_equal_to_position() {
        let md = crate::parse(&XML.replace(r#"valueReference="1""#, r#"valueReference="7""#)).unwrap();
        let e = generate(&md).unwrap_err();
        assert!(e.0.contains("\"y\"") && e.0.contains("valueReference 7"), "{e}");
    }

    #[test]
    fn rejects_outputs_missing_from_model_structure() {
        let md = crate::parse(&XML.replace(r#"<Unknown index="2" dependencies=""/>"#, "")).unwrap();
        assert!(generate(&md).unwrap_err().0.contains("ModelStructure/Outputs"));
    }

    #[test]
    fn rejects_start_outside_bounds() {
        let md = crate::parse(&XML.replace(r#"start="1.5""#, r#"start="-1""#)).unwrap();
        assert!(generate(&md).unwrap_err().0.contains("outside [min, max]"));
    }

    #[test]
    fn rejects_units_not_defined() {
        let md = crate::parse(&XML.replace(r#"<Real/>"#, r#"<Real unit="rad/s"/>"#)).unwrap();
        let e = generate(&md).unwrap_err();
        assert!(e.0.contains("\"y\"") && e.0.contains("rad/s"), "{e}");
        let defined = XML.replace(r#"<Real/>"#, r#"<Real unit="rad/s"/>"#).replace(
            "<ModelVariables>",
            r#"<UnitDefinitions><Unit name="rad/s"/></UnitDefinitions><ModelVariables>"#,
        );
        generate(&crate::parse(&defined).unwrap()).unwrap();
    }

    #[test]
    fn constant_names() {
        assert_eq!(const_name("r.hip1.flex.rg"), "R_HIP1_FLEX_RG");
        assert_eq!(const_name("2x"), "_2X");
    }
}
