//! The start values of an instance: those of the modelDescription.xml in the FMU's own archive.
//!
//! An FMU is built with its model description compiled in; an archive may carry a copy whose
//! start values were edited (`gait pack SCENARIO` writes a scenario's parameter sets so, for
//! tools such as fmpy's `simulate_ssp` that apply no SSP parameter bindings). The archive's file
//! is found beside `resources/`; when it is the built one (the usual case: one string compare)
//! or absent (an importer without a resource location), the built start values hold.

use crate::{BaseType, Causality, ModelInfo, Values, Variable};
use std::path::Path;

/// The instance's start values: the built ones, overridden by the archive's description when
/// it differs from the built one. An archive description that does not belong to this binary
/// (another GUID, a variable missing or changed) or holds a start value its variable refuses is
/// an error that names it.
pub fn start_values(info: &ModelInfo, resources: Option<&Path>) -> Result<Values, String> {
    let mut values = Values::from_start(info);
    let Some(file) = resources.and_then(Path::parent).map(|d| d.join("modelDescription.xml")) else {
        return Ok(values);
    };
    let Ok(text) = std::fs::read_to_string(&file) else {
        return Ok(values);
    };
    if text == info.model_description || text == info.model_description3 {
        return Ok(values);
    }
    let what = file.display();
    let md = fmi2_model_description::parse(&text).map_err(|e| format!("{what}: {e}"))?;
    if md.guid != info.guid {
        return Err(format!(
            "{what}: GUID {:?} is not this FMU's {}: the archive's description belongs to another binary",
            md.guid, info.guid
        ));
    }
    for v in info.variables {
        let theirs = md
            .variable(v.name)
            .ok_or_else(|| format!("{what}: no variable {:?}", v.name))?;
        if theirs.value_reference != v.vr || theirs.base_type() != Some(v.base_type) || theirs.causality != v.causality
        {
            return Err(format!(
                "{what}: variable {:?} differs from the built one in its value reference, type or causality",
                v.name
            ));
        }
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        if let Some(x) = theirs.start().filter(|&x| x != values.get(v.vr)) {
            check(v, x).map_err(|e| format!("{what}: start value of {:?}: {e}", v.name))?;
            values.set(v.vr, x);
        }
    }
    Ok(values)
}

fn check(v: &Variable, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("{x} is not a finite number"));
    }
    if matches!(v.base_type, BaseType::Integer | BaseType::Boolean) && x.fract() != 0.0 {
        return Err(format!("{x} is not an integer"));
    }
    if x < v.min || x > v.max {
        return Err(format!("{x} is outside its range [{}, {}]", v.min, v.max));
    }
    Ok(())
}
