//! The start values of an instance: those of the modelDescription.xml in the FMU's own archive.
//!
//! An FMU is built with its model description compiled in; an archive may carry a copy whose
//! start values were edited (`gait pack SCENARIO` writes a scenario's parameter sets so, for
//! tools such as fmpy's `simulate_ssp` that apply no SSP parameter bindings). The archive's file
//! is found beside `resources/`; when it is the built one (the usual case: one string compare)
//! or absent (an importer without a resource location), the built start values hold.

use crate::{Causality, ModelInfo, Values};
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
            if let Some(why) = v.refuses(x) {
                return Err(format!("{what}: start value of {:?}: {x} {why}", v.name));
            }
            values.set(v.vr, x);
        }
    }
    Ok(values)
}
