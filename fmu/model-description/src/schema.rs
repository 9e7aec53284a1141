//! serde types for the parts of `modelDescription.xml` the project reads, and the checks the
//! project's FMU and master code rely on.

use crate::{BaseType, Causality, Initial, Variability};
use serde::Deserialize;
use std::collections::{HashMap, HashSet};
use std::path::Path;

#[derive(Debug, Clone, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    #[serde(rename = "CoSimulation", default)]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "LogCategories", default)]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "UnitDefinitions", default)]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", default)]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "DefaultExperiment", default)]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

#[derive(Debug, Clone, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<UnitDefinition>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct UnitDefinition {
    #[serde(rename = "@name")]
    pub name: String,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub types: Vec<SimpleType>,
}

/// A declared type; the project declares enumerations only.
#[derive(Debug, Clone, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<EnumerationType>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<EnumerationItem>,
}

/// One choice of an enumeration: its name, its value (what `fmi2SetInteger` passes) and what
/// it means.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct EnumerationItem {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i64,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", default)]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", default)]
    pub stop_time: Option<f64>,
    #[serde(rename = "@stepSize", default)]
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", default)]
    pub initial: Option<Initial>,
    #[serde(rename = "Real", default)]
    pub real: Option<TypeAttributes>,
    #[serde(rename = "Integer", default)]
    pub integer: Option<TypeAttributes>,
    #[serde(rename = "Boolean", default)]
    pub boolean: Option<BooleanAttributes>,
    #[serde(rename = "String", default)]
    pub string: Option<StringAttributes>,
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<EnumerationAttributes>,
    /// the items of an enumeration's declared type (filled in when the description is parsed)
    #[serde(skip)]
    pub items: Vec<EnumerationItem>,
}

/// Attributes of `<Enumeration>`: the declared type's name, and the start and bounds as values.
#[derive(Debug, Clone, Default, Deserialize)]
pub struct EnumerationAttributes {
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    #[serde(rename = "@start", default)]
    pub start: Option<f64>,
    #[serde(rename = "@min", default)]
    pub min: Option<f64>,
    #[serde(rename = "@max", default)]
    pub max: Option<f64>,
}

/// Attributes of `<Real>` and `<Integer>` (integers parse exactly as f64).
#[derive(Debug, Clone, Default, Deserialize)]
pub struct TypeAttributes {
    #[serde(rename = "@start", default)]
    pub start: Option<f64>,
    #[serde(rename = "@min", default)]
    pub min: Option<f64>,
    #[serde(rename = "@max", default)]
    pub max: Option<f64>,
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct BooleanAttributes {
    #[serde(rename = "@start", default)]
    pub start: Option<bool>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct StringAttributes {
    #[serde(rename = "@start", default)]
    pub start: Option<String>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    pub outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", default)]
    pub initial_unknowns: Option<Unknowns>,
}

#[derive(Debug, Clone, Default, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Unknown {
    /// 1-based index into `ModelVariables`.
    #[serde(rename = "@index")]
    pub index: usize,
    #[serde(rename = "@dependencies", default)]
    pub dependencies: Option<String>,
}

impl ScalarVariable {
    /// The FMI base type; an enumeration is an Integer to the FMI 2.0 API.
    pub fn base_type(&self) -> Option<BaseType> {
        match (
            &self.real,
            &self.integer,
            &self.boolean,
            &self.string,
            &self.enumeration,
        ) {
            (Some(_), None, None, None, None) => Some(BaseType::Real),
            (None, Some(_), None, None, None) | (None, None, None, None, Some(_)) => Some(BaseType::Integer),
            (None, None, Some(_), None, None) => Some(BaseType::Boolean),
            (None, None, None, Some(_), None) => Some(BaseType::String),
            _ => None,
        }
    }

    /// Start value as f64 (Boolean: 0/1); `None` for strings or when absent.
    pub fn start(&self) -> Option<f64> {
        if let Some(r) = self.real.as_ref().or(self.integer.as_ref()) {
            return r.start;
        }
        if let Some(e) = &self.enumeration {
            return e.start;
        }
        self.boolean
            .as_ref()
            .and_then(|b| b.start)
            .map(|b| if b { 1.0 } else { 0.0 })
    }

    pub fn min(&self) -> Option<f64> {
        match &self.enumeration {
            Some(e) => e.min,
            None => self.real.as_ref().or(self.integer.as_ref()).and_then(|r| r.min),
        }
    }

    pub fn max(&self) -> Option<f64> {
        match &self.enumeration {
            Some(e) => e.max,
            None => self.real.as_ref().or(self.integer.as_ref()).and_then(|r| r.max),
        }
    }

    /// For an enumeration, the item a value chooses (`None` when it is no item's value, or
    /// the variable is no enumeration).
    pub fn item(&self, value: f64) -> Option<&EnumerationItem> {
        self.items.iter().find(|i| i.value as f64 == value)
    }

    pub fn unit(&self) -> Option<&str> {
        self.real.as_ref().and_then(|r| r.unit.as_deref())
    }
}

/// Error while reading or checking a model description; the message names the culprit.
#[derive(Debug, Clone, PartialEq)]
pub struct DescriptionError(pub String);

impl std::fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DescriptionError {}

/// Parse a model description from XML text.
/// Only the root's `fmiVersion`: read first, so that another version of the standard is named as
/// such instead of failing on the first attribute FMI 2.0 requires and it lacks.
#[derive(Deserialize)]
struct VersionOnly {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
}

/// The version a model description declares (`fmiVersion`), when it has one.
pub fn fmi_version(xml: &str) -> Option<String> {
    quick_xml::de::from_str::<VersionOnly>(xml).ok().map(|v| v.fmi_version)
}

pub fn parse(xml: &str) -> Result<ModelDescription, DescriptionError> {
    if let Ok(VersionOnly { fmi_version }) = quick_xml::de::from_str::<VersionOnly>(xml) {
        if fmi_version != "2.0" {
            let standard = match fmi_version.split('.').next() {
                Some(major) if major.chars().all(|c| c.is_ascii_digit()) && !major.is_empty() => {
                    format!("an FMI {major} model description")
                }
                _ => "not an FMI 2.0 model description".to_string(),
            };
            return Err(DescriptionError(format!(
                "fmiVersion is {fmi_version:?}: {standard}; only FMI 2.0 is read here"
            )));
        }
    }
    parse_fmi2(xml)
}

pub(crate) fn parse_fmi2(xml: &str) -> Result<ModelDescription, DescriptionError> {
    let mut md: ModelDescription =
        quick_xml::de::from_str(xml).map_err(|e| DescriptionError(format!("invalid modelDescription: {e}")))?;
    // each enumeration variable carries its declared type's items, so a value can be checked
    // and named without the whole description
    let types: HashMap<String, Vec<EnumerationItem>> = md
        .type_definitions
        .iter()
        .flat_map(|t| &t.types)
        .filter_map(|t| Some((t.name.clone(), t.enumeration.as_ref()?.items.clone())))
        .collect();
    for v in &mut md.model_variables.variables {
        if let Some(e) = &v.enumeration {
            v.items = types.get(&e.declared_type).cloned().unwrap_or_default();
        }
    }
    Ok(md)
}

/// Read and parse a model description file.
pub fn read(path: &Path) -> Result<ModelDescription, DescriptionError> {
    let xml =
        std::fs::read_to_string(path).map_err(|e| DescriptionError(format!("cannot read {}: {e}", path.display())))?;
    parse(&xml).map_err(|e| DescriptionError(format!("{}: {e}", path.display())))
}

impl ModelDescription {
    pub fn variables(&self) -> &[ScalarVariable] {
        &self.model_variables.variables
    }

    /// Index (0-based) of the variable with this name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables().iter().position(|v| v.name == name)
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables().iter().find(|v| v.name == name)
    }

    pub fn log_category_names(&self) -> Vec<&str> {
        self.log_categories
            .iter()
            .flat_map(|c| c.categories.iter().map(|c| c.name.as_str()))
            .collect()
    }

    /// The project's rules for its own FMUs, on top of what FMI 2.0 requires:
    /// FMI 2.0 co-simulation; value references equal the 0-based position (so the runtime indexes
    /// a flat array); unique names; a start value on every input and parameter, inside min/max;
    /// `ModelStructure/Outputs` lists exactly the outputs, in order.
    pub fn validate(&self) -> Result<(), DescriptionError> {
        let err = |m: String| Err(DescriptionError(m));
        if self.fmi_version != "2.0" {
            return err(format!("fmiVersion is {:?}, expected \"2.0\"", self.fmi_version));
        }
        if self.co_simulation.is_none() {
            return err("no <CoSimulation> element".into());
        }
        let units: HashSet<&str> = self
            .unit_definitions
            .iter()
            .flat_map(|u| u.units.iter().map(|u| u.name.as_str()))
            .collect();
        let mut names = HashSet::new();
        for (i, v) in self.variables().iter().enumerate() {
            let at = || format!("variable {:?} (position {i})", v.name);
            if !names.insert(v.name.as_str()) {
                return err(format!("{}: duplicate name", at()));
            }
            if let Some(u) = v.unit().filter(|u| !units.contains(u)) {
                return err(format!("{}: unit {u:?} is not in <UnitDefinitions>", at()));
            }
            if v.value_reference as usize != i {
                return err(format!(
                    "{}: valueReference {} must equal its 0-based position",
                    at(),
                    v.value_reference
                ));
            }
            let Some(ty) = v.base_type() else {
                return err(format!(
                    "{}: needs exactly one of Real, Integer, Boolean, String, Enumeration",
                    at()
                ));
            };
            if let Some(e) = &v.enumeration {
                if v.items.is_empty() {
                    return err(format!(
                        "{}: declaredType {:?} is not an enumeration of <TypeDefinitions>",
                        at(),
                        e.declared_type
                    ));
                }
                if let Some(s) = v.start().filter(|s| v.item(*s).is_none()) {
                    return err(format!("{}: start {s} is not a value of {}", at(), e.declared_type));
                }
            }
            if ty != BaseType::Real && v.variability == Variability::Continuous {
                return err(format!(
                    "{}: a {} variable cannot be continuous (FMI 2.0: only a Real can): make it discrete",
                    at(),
                    ty.name()
                ));
            }
            let needs_start = matches!(v.causality, Causality::Input | Causality::Parameter);
            if needs_start && v.start().is_none() && ty != BaseType::String {
                return err(format!("{}: inputs and parameters need a start value", at()));
            }
            if v.causality == Causality::Parameter
                && !matches!(v.variability, Variability::Fixed | Variability::Tunable)
            {
                return err(format!("{}: a parameter must be fixed or tunable", at()));
            }
            if v.causality == Causality::Output && v.start().is_some() && v.initial != Some(Initial::Exact) {
                return err(format!("{}: a calculated output must not have a start value", at()));
            }
            if let (Some(lo), Some(hi)) = (v.min(), v.max()) {
                if lo > hi {
                    return err(format!("{}: min {lo} > max {hi}", at()));
                }
            }
            if let Some(s) = v.start() {
                if v.min().is_some_and(|lo| s < lo) || v.max().is_some_and(|hi| s > hi) {
                    return err(format!("{}: start {s} outside [min, max]", at()));
                }
            }
        }
        let outputs: Vec<usize> = self
            .variables()
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i + 1)
            .collect();
        let listed: Vec<usize> = self
            .model_structure
            .outputs
            .iter()
            .flat_map(|o| o.unknowns.iter().map(|u| u.index))
            .collect();
        if outputs != listed {
            return err(format!(
                "ModelStructure/Outputs lists indices {listed:?} but the outputs are at {outputs:?}"
            ));
        }
        Ok(())
    }

    /// Map name → 0-based index, for importers.
    pub fn name_index(&self) -> HashMap<&str, usize> {
        self.variables()
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.as_str(), i))
            .collect()
    }
}
