//! An FMI 3.0 model description as the master sees one: its scalar Float64, Int32 and Boolean
//! variables as the FMI 2.0 [`ModelDescription`] the rest of the project reads (Real, Integer,
//! Boolean; the same names, value references, causalities, starts and bounds). Arrays, the
//! other FMI 3.0 types, clocks and the independent variable are left out: the master connects
//! and records no such variable.

use crate::{DescriptionError, ModelDescription};
use serde::Deserialize;
use std::fmt::Write;

#[derive(Deserialize)]
struct Root {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: String,
    #[serde(rename = "@description", default)]
    description: Option<String>,
    #[serde(rename = "CoSimulation", default)]
    co_simulation: Option<CoSimulation>,
    #[serde(rename = "ModelVariables")]
    model_variables: Variables,
}

#[derive(Deserialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    can_get_and_set: Option<String>,
    #[serde(rename = "@canSerializeFMUState", default)]
    can_serialize: Option<String>,
}

#[derive(Deserialize, Default)]
struct Variables {
    #[serde(rename = "$value", default)]
    variables: Vec<Variable>,
}

#[derive(Deserialize)]
enum Variable {
    Float64(Attributes),
    Int32(Attributes),
    Boolean(Attributes),
    #[serde(other)]
    Other,
}

#[derive(Deserialize)]
struct Attributes {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", default)]
    description: Option<String>,
    #[serde(rename = "@causality", default)]
    causality: Option<String>,
    #[serde(rename = "@variability", default)]
    variability: Option<String>,
    #[serde(rename = "@initial", default)]
    initial: Option<String>,
    #[serde(rename = "@start", default)]
    start: Option<String>,
    #[serde(rename = "@min", default)]
    min: Option<String>,
    #[serde(rename = "@max", default)]
    max: Option<String>,
    #[serde(rename = "Dimension", default)]
    dimensions: Vec<serde::de::IgnoredAny>,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Parse an FMI 3.0 model description into the FMI 2.0 form (see the module's docs). Its
/// `fmi_version` stays "3.0" and its `guid` is the instantiation token.
pub fn parse(xml: &str) -> Result<ModelDescription, DescriptionError> {
    let root: Root =
        quick_xml::de::from_str(xml).map_err(|e| DescriptionError(format!("invalid FMI 3.0 modelDescription: {e}")))?;
    if !root.fmi_version.starts_with("3.") {
        return Err(DescriptionError(format!(
            "fmiVersion is {:?}, not 3.x",
            root.fmi_version
        )));
    }
    let mut x = format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\">",
        escape(&root.model_name),
        escape(&root.instantiation_token),
        escape(root.description.as_deref().unwrap_or(""))
    );
    if let Some(cs) = &root.co_simulation {
        write!(
            x,
            "<CoSimulation modelIdentifier=\"{}\" canGetAndSetFMUstate=\"{}\" canSerializeFMUstate=\"{}\"/>",
            escape(&cs.model_identifier),
            cs.can_get_and_set.as_deref().unwrap_or("false"),
            cs.can_serialize.as_deref().unwrap_or("false")
        )
        .unwrap();
    }
    x += "<ModelVariables>";
    for v in &root.model_variables.variables {
        let (element, a) = match v {
            Variable::Float64(a) => ("Real", a),
            Variable::Int32(a) => ("Integer", a),
            Variable::Boolean(a) => ("Boolean", a),
            Variable::Other => continue,
        };
        let causality = a.causality.as_deref().unwrap_or("local");
        if !a.dimensions.is_empty() || matches!(causality, "independent" | "structuralParameter") {
            continue;
        }
        let attribute = |name: &str, value: &Option<String>| {
            value
                .as_ref()
                .map_or(String::new(), |v| format!(" {name}=\"{}\"", escape(v)))
        };
        write!(
            x,
            "<ScalarVariable name=\"{}\" valueReference=\"{}\"{} causality=\"{causality}\"{}{}><{element}{}{}{}/></ScalarVariable>",
            escape(&a.name),
            a.value_reference,
            attribute("description", &a.description),
            attribute("variability", &a.variability),
            attribute("initial", &a.initial),
            attribute("start", &a.start),
            attribute("min", &a.min),
            attribute("max", &a.max),
        )
        .unwrap();
    }
    x += "</ModelVariables><ModelStructure/></fmiModelDescription>";
    let mut md = crate::schema::parse_fmi2(&x)?;
    md.fmi_version = root.fmi_version;
    Ok(md)
}
