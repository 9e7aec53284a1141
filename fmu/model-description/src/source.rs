//! The model description's source: `modelDescription/<model>.toml`, where each variable is
//! written once and repeated blocks (per side, per CPG, per muscle) are written as loops over
//! named lists. [`xml`] expands it into the FMI 2.0 `modelDescription.xml`: value references
//! numbered by position, the `ModelStructure` derived from the causalities, and what every FMU of
//! the project shares (the co-simulation capabilities and log categories of the `fmi2-export`
//! layer) added, so a model's source only describes the model. FMU crates build their code from
//! it at build time ([`crate::codegen::build_script`]), `cargo xtask package` puts the XML into
//! the FMU.
//!
//! ```toml
//! model_name = "m"
//! guid = "{…}"
//! description = "what the model is"
//! units = [{ name = "s", s = 1 }]
//! lists = { side = ["r", "l"] }
//! [[types]]                       # enumerations
//! name = "Method"
//! items = [{ name = "euler", value = 0, description = "…" }]
//! [[variable]]
//! name = "gain"
//! causality = "parameter"
//! variability = "tunable"
//! type = "Real"
//! start = 1.0
//! [[variable]]
//! for = ["side"]                  # a block repeated for each side, in order
//! [[variable.block]]
//! name = "{side}.force"
//! description = "force on the {side} foot"
//! causality = "input"
//! type = "Real"
//! start = 0.0
//! ```
//!
//! Hand-written because no crate of the field generates FMI descriptions from a table: the FMU
//! export crates (`rust-fmi`'s and others') read or derive them from Rust types, which would
//! put the contract inside one FMU's code.

use crate::{Causality, DescriptionError, Initial, Variability};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

/// The log categories the shared FMI layer (`fmi2-export`) logs to.
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    ("logEvents", "initialization, resets, state save and restore"),
    ("logStatusWarning", "warnings"),
    ("logStatusDiscard", "steps refused"),
    ("logStatusError", "errors: bad calls, bad values"),
    ("logAll", "everything"),
];

/// The FMI 3.0 co-simulation capabilities of the same layer (no event mode, no intermediate
/// updates, no early return).
const CO_SIMULATION_3: &str = "canHandleVariableCommunicationStepSize=\"true\" \
    canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" \
    providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" hasEventMode=\"false\" \
    providesIntermediateUpdate=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\"";

/// The co-simulation capabilities the shared FMI layer gives every FMU.
const CO_SIMULATION: &str = "canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" \
    canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" \
    canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Source {
    model_name: String,
    guid: String,
    description: String,
    default_experiment: Experiment,
    #[serde(default)]
    units: Vec<BTreeMap<String, toml::Value>>,
    #[serde(default)]
    lists: BTreeMap<String, Vec<String>>,
    #[serde(default)]
    types: Vec<EnumerationSource>,
    #[serde(rename = "variable")]
    variables: Vec<Entry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Experiment {
    start_time: f64,
    stop_time: f64,
    step_size: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct EnumerationSource {
    name: String,
    #[serde(default)]
    description: Option<String>,
    items: Vec<ItemSource>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ItemSource {
    name: String,
    value: i64,
    #[serde(default)]
    description: Option<String>,
}

/// A list a loop runs over: one of the source's `lists` by name, or written in place
/// (`{ group = ["hip1.ext", "knee.ext"] }`).
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum Loop {
    Named(String),
    Inline(BTreeMap<String, Vec<String>>),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
enum TypeName {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One variable, or (with `block`) a block of them; with `for`, repeated for each combination of
/// its lists' values (the first list outermost), `{list}` in names and descriptions replaced.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    #[serde(default, rename = "for")]
    loops: Vec<Loop>,
    #[serde(default)]
    block: Vec<Entry>,
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    #[serde(default)]
    causality: Option<Causality>,
    #[serde(default)]
    variability: Option<Variability>,
    #[serde(default)]
    initial: Option<Initial>,
    #[serde(rename = "type")]
    type_name: Option<TypeName>,
    #[serde(default)]
    declared_type: Option<String>,
    #[serde(default)]
    start: Option<toml::Value>,
    #[serde(default)]
    min: Option<f64>,
    #[serde(default)]
    max: Option<f64>,
    #[serde(default)]
    unit: Option<String>,
    /// where the model's Rust code keeps the value (a place such as `rg.step` or
    /// `cpg[{cpg#}].w_m`, `{list#}` the loop's index): the model's build script generates its
    /// parameter table from it ([`fields`])
    #[serde(default)]
    field: Option<String>,
}

/// A variable with its loops expanded.
struct Variable<'a> {
    name: String,
    description: Option<String>,
    field: Option<String>,
    entry: &'a Entry,
}

fn err<T>(m: String) -> Result<T, DescriptionError> {
    Err(DescriptionError(m))
}

/// XML attribute text.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// ` description="…"`, or nothing without one.
fn description_attribute(d: Option<&str>) -> String {
    d.map_or(String::new(), |d| format!(" description=\"{}\"", escape(d)))
}

/// A Real written so that it parses back to the same f64.
fn real(x: f64) -> String {
    format!("{x:?}")
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

impl Source {
    /// Every variable in order, the loops expanded.
    fn expand(&self) -> Result<Vec<Variable<'_>>, DescriptionError> {
        let mut out = Vec::new();
        for entry in &self.variables {
            let mut lists: Vec<(&str, &[String])> = Vec::new();
            for l in &entry.loops {
                match l {
                    Loop::Named(name) => match self.lists.get(name) {
                        Some(values) => lists.push((name, values)),
                        None => return err(format!("for {name:?}: no such list in `lists`")),
                    },
                    Loop::Inline(table) => {
                        for (name, values) in table {
                            lists.push((name, values));
                        }
                    }
                }
            }
            let members: Vec<&Entry> = if entry.block.is_empty() {
                vec![entry]
            } else if entry.name.is_some() {
                return err(format!("{:?}: a block has no name of its own", entry.name));
            } else {
                entry.block.iter().collect()
            };
            let combos = lists
                .iter()
                .fold(vec![Vec::<(&str, &str, usize)>::new()], |acc, (name, values)| {
                    acc.iter()
                        .flat_map(|c| {
                            values.iter().enumerate().map(move |(i, v)| {
                                let mut next = c.clone();
                                next.push((name, v.as_str(), i));
                                next
                            })
                        })
                        .collect()
                });
            for combo in &combos {
                for m in &members {
                    if !entry.block.is_empty() && (!m.block.is_empty() || !m.loops.is_empty()) {
                        return err("blocks do not nest: loop over several lists in one `for`".into());
                    }
                    let fill = |text: &str| {
                        combo.iter().fold(text.to_string(), |t, (k, v, i)| {
                            t.replace(&format!("{{{k}}}"), v)
                                .replace(&format!("{{{k}#}}"), &i.to_string())
                        })
                    };
                    let Some(name) = &m.name else {
                        return err("a variable needs a name".into());
                    };
                    let name = fill(name);
                    if name.contains('{') {
                        return err(format!("{name}: a {{list}} that no `for` of its block names"));
                    }
                    out.push(Variable {
                        description: m.description.as_deref().map(fill),
                        field: m.field.as_deref().map(fill),
                        name,
                        entry: m,
                    });
                }
            }
        }
        Ok(out)
    }

    fn enumeration(&self, name: &str) -> Option<&EnumerationSource> {
        self.types.iter().find(|t| t.name == name)
    }

    /// The type element of one variable (`<Real start=… />`).
    /// A variable's type element (FMI 2.0: `<Real start=…/>` inside its ScalarVariable) or, for
    /// FMI 3.0, its element's name and the attributes it adds (`Float64`, ` start=…`).
    fn type_element(&self, v: &Variable) -> Result<String, DescriptionError> {
        let (ty, attrs) = self.type_attributes(v)?;
        Ok(format!("<{ty:?}{attrs}/>"))
    }

    fn type_attributes(&self, v: &Variable) -> Result<(TypeName, String), DescriptionError> {
        let e = v.entry;
        let at = |m: &str| DescriptionError(format!("{}: {m}", v.name));
        let ty = e
            .type_name
            .ok_or_else(|| at("needs a type (Real, Integer, Boolean, String, Enumeration)"))?;
        let mut attrs = String::new();
        let number = |x: &toml::Value| match x {
            toml::Value::Float(f) => Some(*f),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        if let Some(d) = &e.declared_type {
            if ty != TypeName::Enumeration {
                return Err(at("only an Enumeration has a declared_type"));
            }
            write!(attrs, " declaredType=\"{}\"", escape(d)).unwrap();
        }
        if let Some(s) = &e.start {
            let text = match (ty, s) {
                (TypeName::Real, s) => real(number(s).ok_or_else(|| at("a Real's start is a number"))?),
                (TypeName::Integer | TypeName::Enumeration, toml::Value::Integer(i)) => i.to_string(),
                (TypeName::Boolean, toml::Value::Boolean(b)) => b.to_string(),
                (TypeName::String, toml::Value::String(t)) => escape(t),
                _ => return Err(at(&format!("start {s} does not fit its type {ty:?}"))),
            };
            write!(attrs, " start=\"{text}\"").unwrap();
        }
        let (mut min, mut max) = (e.min, e.max);
        if ty == TypeName::Enumeration {
            let d = e
                .declared_type
                .as_deref()
                .ok_or_else(|| at("an Enumeration needs a declared_type"))?;
            let t = self
                .enumeration(d)
                .ok_or_else(|| at(&format!("declared_type {d:?} is not in `types`")))?;
            // the bounds an importer checks are the items' range
            min = min.or(t.items.iter().map(|i| i.value as f64).reduce(f64::min));
            max = max.or(t.items.iter().map(|i| i.value as f64).reduce(f64::max));
        }
        let bound = |x: f64| match ty {
            TypeName::Integer | TypeName::Enumeration => format!("{}", x as i64),
            _ => real(x),
        };
        if let Some(x) = min {
            write!(attrs, " min=\"{}\"", bound(x)).unwrap();
        }
        if let Some(x) = max {
            write!(attrs, " max=\"{}\"", bound(x)).unwrap();
        }
        if let Some(u) = &e.unit {
            write!(attrs, " unit=\"{}\"", escape(u)).unwrap();
        }
        Ok((ty, attrs))
    }

    fn to_xml(&self, source_name: &str, version: Version) -> Result<String, DescriptionError> {
        let v3 = version == Version::Fmi3;
        let mut x = String::new();
        let w = &mut x;
        writeln!(w, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>").unwrap();
        writeln!(
            w,
            "<fmiModelDescription fmiVersion=\"{}\" modelName=\"{}\" {}=\"{}\"\n  description=\"{}\"\n  \
             generationTool=\"fmi2-model-description, from {}: edit that file, not this one\"\n  \
             variableNamingConvention=\"structured\"{}>",
            if v3 { "3.0" } else { "2.0" },
            escape(&self.model_name),
            if v3 { "instantiationToken" } else { "guid" },
            escape(&self.guid),
            escape(&self.description),
            escape(source_name),
            if v3 { "" } else { " numberOfEventIndicators=\"0\"" }
        )
        .unwrap();
        writeln!(
            w,
            "  <CoSimulation modelIdentifier=\"{}\" {}/>",
            escape(&self.model_name),
            if v3 { CO_SIMULATION_3 } else { CO_SIMULATION }
        )
        .unwrap();
        if !self.units.is_empty() {
            writeln!(w, "  <UnitDefinitions>").unwrap();
            for u in &self.units {
                let name = u
                    .get("name")
                    .and_then(|n| n.as_str())
                    .ok_or_else(|| DescriptionError(format!("unit {u:?}: needs a name")))?;
                let mut base = String::new();
                for (k, v) in u.iter().filter(|(k, _)| *k != "name") {
                    let exponent = v.as_integer().ok_or_else(|| {
                        DescriptionError(format!("unit {name}: exponent {k} = {v} is not an integer"))
                    })?;
                    write!(base, " {k}=\"{exponent}\"").unwrap();
                }
                writeln!(w, "    <Unit name=\"{}\"><BaseUnit{base}/></Unit>", escape(name)).unwrap();
            }
            writeln!(w, "  </UnitDefinitions>").unwrap();
        }
        if !self.types.is_empty() {
            writeln!(w, "  <TypeDefinitions>").unwrap();
            for t in &self.types {
                let description = description_attribute(t.description.as_deref());
                if v3 {
                    writeln!(w, "    <EnumerationType name=\"{}\"{description}>", escape(&t.name)).unwrap();
                } else {
                    writeln!(w, "    <SimpleType name=\"{}\"{description}>", escape(&t.name)).unwrap();
                    writeln!(w, "      <Enumeration>").unwrap();
                }
                for i in &t.items {
                    let description = description_attribute(i.description.as_deref());
                    writeln!(
                        w,
                        "        <Item name=\"{}\" value=\"{}\"{description}/>",
                        escape(&i.name),
                        i.value
                    )
                    .unwrap();
                }
                if v3 {
                    writeln!(w, "    </EnumerationType>").unwrap();
                } else {
                    writeln!(w, "      </Enumeration>").unwrap();
                    writeln!(w, "    </SimpleType>").unwrap();
                }
            }
            writeln!(w, "  </TypeDefinitions>").unwrap();
        }
        writeln!(w, "  <LogCategories>").unwrap();
        for (name, description) in LOG_CATEGORIES {
            writeln!(w, "    <Category name=\"{name}\" description=\"{description}\"/>").unwrap();
        }
        writeln!(w, "  </LogCategories>").unwrap();
        let e = &self.default_experiment;
        writeln!(
            w,
            "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
            real(e.start_time),
            real(e.stop_time),
            real(e.step_size)
        )
        .unwrap();
        writeln!(w, "  <ModelVariables>").unwrap();
        let variables = self.expand()?;
        let (mut outputs, mut initial_unknowns) = (Vec::new(), Vec::new());
        for (i, v) in variables.iter().enumerate() {
            let e = v.entry;
            let causality = e.causality.unwrap_or_default();
            let variability = e.variability.unwrap_or_default();
            let mut attrs = format!(
                "name=\"{}\" valueReference=\"{i}\"{}",
                escape(&v.name),
                description_attribute(v.description.as_deref())
            );
            write!(
                attrs,
                " causality=\"{}\" variability=\"{}\"",
                causality_name(causality),
                variability_name(variability)
            )
            .unwrap();
            if let Some(init) = e.initial {
                write!(attrs, " initial=\"{}\"", initial_name(init)).unwrap();
            }
            if v3 {
                // FMI 3.0: one element per variable, named by its type
                let (ty, typed) = self.type_attributes(v)?;
                let element = match ty {
                    TypeName::Real => "Float64",
                    TypeName::Integer => "Int32",
                    TypeName::Boolean => "Boolean",
                    TypeName::String => "String",
                    TypeName::Enumeration => "Enumeration",
                };
                writeln!(w, "    <{element} {attrs}{typed}/>").unwrap();
            } else {
                writeln!(
                    w,
                    "    <!-- {} --><ScalarVariable {attrs}>{}</ScalarVariable>",
                    i + 1,
                    self.type_element(v)?
                )
                .unwrap();
            }
            match causality {
                Causality::Output => {
                    outputs.push(i + 1);
                    initial_unknowns.push(i + 1);
                }
                Causality::CalculatedParameter => initial_unknowns.push(i + 1),
                _ => {}
            }
        }
        if v3 {
            // FMI 3.0 requires one independent variable: the time, on the reference after the
            // model's (the layer answers no call on it)
            writeln!(
                w,
                "    <Float64 name=\"time\" valueReference=\"{}\" description=\"the simulation time\" \
                 causality=\"independent\" variability=\"continuous\"/>",
                variables.len()
            )
            .unwrap();
        }
        writeln!(w, "  </ModelVariables>").unwrap();
        writeln!(w, "  <ModelStructure>").unwrap();
        // outputs are computed at the end of a step from the inputs held over it: no direct
        // feedthrough, so no dependencies
        if v3 {
            // FMI 3.0 names them by value reference (here: position − 1)
            for i in &outputs {
                writeln!(w, "    <Output valueReference=\"{}\" dependencies=\"\"/>", i - 1).unwrap();
            }
            for i in &initial_unknowns {
                writeln!(w, "    <InitialUnknown valueReference=\"{}\"/>", i - 1).unwrap();
            }
            writeln!(w, "  </ModelStructure>").unwrap();
            writeln!(w, "</fmiModelDescription>").unwrap();
            return Ok(x);
        }
        writeln!(w, "    <Outputs>").unwrap();
        for i in &outputs {
            writeln!(w, "      <Unknown index=\"{i}\" dependencies=\"\"/>").unwrap();
        }
        writeln!(w, "    </Outputs>").unwrap();
        writeln!(w, "    <InitialUnknowns>").unwrap();
        for i in &initial_unknowns {
            writeln!(w, "      <Unknown index=\"{i}\"/>").unwrap();
        }
        writeln!(w, "    </InitialUnknowns>").unwrap();
        writeln!(w, "  </ModelStructure>").unwrap();
        writeln!(w, "</fmiModelDescription>").unwrap();
        Ok(x)
    }
}

/// (variable name, field) of every variable with a `field`, in the contract's order: where the
/// model's Rust code keeps each value, for its build script's tables.
pub fn fields(path: &Path) -> Result<Vec<(String, String)>, DescriptionError> {
    let source = read_source(path)?;
    let variables = source
        .expand()
        .map_err(|e| DescriptionError(format!("{}: {e}", path.display())))?;
    Ok(variables.into_iter().filter_map(|v| Some((v.name, v.field?))).collect())
}

/// The list a source names `name` (for a crate's build script to check its own constants
/// against the contract).
pub fn list(path: &Path, name: &str) -> Result<Vec<String>, DescriptionError> {
    let source = read_source(path)?;
    source
        .lists
        .get(name)
        .cloned()
        .ok_or_else(|| DescriptionError(format!("{}: no list {name:?}", path.display())))
}

fn read_source(path: &Path) -> Result<Source, DescriptionError> {
    let text =
        std::fs::read_to_string(path).map_err(|e| DescriptionError(format!("cannot read {}: {e}", path.display())))?;
    toml::from_str(&text).map_err(|e| DescriptionError(format!("{}: {e}", path.display())))
}

/// The `modelDescription.xml` of a source file, checked by the project's rules
/// ([`crate::ModelDescription::validate`]).
pub fn xml(path: &Path) -> Result<String, DescriptionError> {
    let source = read_source(path)?;
    let name = path
        .file_name()
        .map_or("the source".into(), |n| n.to_string_lossy().into_owned());
    let xml = source
        .to_xml(&format!("modelDescription/{name}"), Version::Fmi2)
        .map_err(|e| DescriptionError(format!("{}: {e}", path.display())))?;
    let md = crate::parse(&xml).map_err(|e| DescriptionError(format!("{}: {e}", path.display())))?;
    md.validate()
        .map_err(|e| DescriptionError(format!("{}: {e}", path.display())))?;
    Ok(xml)
}

/// The FMI 3.0 `modelDescription.xml` of a source file (the same variables, value references,
/// types, units and defaults as [`xml`]'s FMI 2.0 one, which is checked first): for the FMI 3.0
/// archive of the same binary (`fmi2-export` exports both APIs).
pub fn xml3(path: &Path) -> Result<String, DescriptionError> {
    xml(path)?;
    let source = read_source(path)?;
    let name = path
        .file_name()
        .map_or("the source".into(), |n| n.to_string_lossy().into_owned());
    source
        .to_xml(&format!("modelDescription/{name}"), Version::Fmi3)
        .map_err(|e| DescriptionError(format!("{}: {e}", path.display())))
}

/// Which FMI standard a description is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Version {
    Fmi2,
    Fmi3,
}

/// The parsed description of a source file.
pub fn read(path: &Path) -> Result<crate::ModelDescription, DescriptionError> {
    crate::parse(&xml(path)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(text: &str) -> Result<crate::ModelDescription, DescriptionError> {
        static N: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("md-source-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("m.toml");
        std::fs::write(&file, text).unwrap();
        let md = read(&file);
        std::fs::remove_dir_all(&dir).ok();
        md
    }

    const HEAD: &str = "model_name = 'm'\nguid = '{g}'\ndescription = 'a model'\n\
        default_experiment = { start_time = 0.0, stop_time = 1.0, step_size = 0.001 }\n\
        units = [{ name = 'N', kg = 1, m = 1, s = -2 }]\nlists = { side = ['r', 'l'], half = ['flex', 'ext'] }\n";

    #[test]
    fn blocks_repeat_in_order_and_references_follow_positions() {
        let md = source(&format!(
            "{HEAD}[[variable]]\nname = 'gain'\ncausality = 'parameter'\nvariability = 'tunable'\ntype = 'Real'\nstart = 1\n\
             [[variable]]\nfor = ['side', 'half']\n\
             [[variable.block]]\nname = '{{side}}.{{half}}.force'\ndescription = 'force of {{side}} {{half}}'\ncausality = 'input'\ntype = 'Real'\nstart = 0.0\nunit = 'N'\n\
             [[variable.block]]\nname = '{{side}}.{{half}}.out'\ncausality = 'output'\ninitial = 'calculated'\ntype = 'Real'\nfield = 'out[{{side#}}][{{half#}}]'\n"
        ))
        .unwrap();
        let names: Vec<&str> = md.variables().iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "gain",
                "r.flex.force",
                "r.flex.out",
                "r.ext.force",
                "r.ext.out",
                "l.flex.force",
                "l.flex.out",
                "l.ext.force",
                "l.ext.out"
            ]
        );
        assert!(md
            .variables()
            .iter()
            .enumerate()
            .all(|(i, v)| v.value_reference as usize == i));
        assert_eq!(md.variables()[3].description.as_deref(), Some("force of r ext"));
        assert_eq!(md.variables()[0].start(), Some(1.0));
        let outputs: Vec<usize> = md
            .model_structure
            .outputs
            .unwrap()
            .unknowns
            .iter()
            .map(|u| u.index)
            .collect();
        assert_eq!(outputs, [3, 5, 7, 9]);
    }

    #[test]
    fn the_fmi3_description_read_back_is_the_fmi2_one() {
        let dir = std::env::temp_dir().join(format!("md-fmi3-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("m.toml");
        std::fs::write(
            &file,
            format!(
                "{HEAD}[[variable]]\nname = 'gain'\ncausality = 'parameter'\nvariability = 'tunable'\ntype = 'Real'\nstart = 1.5\nmin = 0\nmax = 9\nunit = 'N'\n\
                 [[variable]]\nname = 'n'\ncausality = 'input'\nvariability = 'discrete'\ntype = 'Integer'\nstart = 3\n\
                 [[variable]]\nname = 'on'\ncausality = 'parameter'\nvariability = 'fixed'\ntype = 'Boolean'\nstart = true\n\
                 [[variable]]\nfor = ['side']\nname = '{{side}}.y'\ncausality = 'output'\ninitial = 'calculated'\ntype = 'Real'\n"
            ),
        )
        .unwrap();
        let two = read(&file).unwrap();
        let xml3 = xml3(&file).unwrap();
        std::fs::remove_dir_all(&dir).ok();
        assert!(
            xml3.contains("fmiVersion=\"3.0\"") && xml3.contains("<Int32 name=\"n\""),
            "{xml3}"
        );
        assert!(xml3.contains("causality=\"independent\""), "{xml3}");
        let three = crate::fmi3::parse(&xml3).unwrap();
        assert_eq!(three.guid, two.guid);
        let key = |md: &crate::ModelDescription| {
            md.variables()
                .iter()
                .map(|v| {
                    (
                        v.name.clone(),
                        v.value_reference,
                        v.base_type(),
                        v.causality,
                        v.variability,
                        v.start(),
                        v.min(),
                        v.max(),
                    )
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(key(&three), key(&two));
    }

    #[test]
    fn fields_name_each_place_with_its_loop_index() {
        let dir = std::env::temp_dir().join(format!("md-fields-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("m.toml");
        std::fs::write(
            &file,
            format!(
                "{HEAD}[[variable]]\nfor = ['side', 'half']\nname = '{{side}}.{{half}}.gain'\ncausality = 'parameter'\n\
                 variability = 'tunable'\ntype = 'Real'\nstart = 1.0\nfield = 'gain[{{side#}}][{{half#}}]'\n\
                 [[variable]]\nname = 'plain'\ncausality = 'parameter'\nvariability = 'fixed'\ntype = 'Boolean'\nstart = true\n"
            ),
        )
        .unwrap();
        let fields = fields(&file).unwrap();
        std::fs::remove_dir_all(&dir).ok();
        let shown: Vec<String> = fields.iter().map(|(n, f)| format!("{n}={f}")).collect();
        assert_eq!(
            shown,
            [
                "r.flex.gain=gain[0][0]",
                "r.ext.gain=gain[0][1]",
                "l.flex.gain=gain[1][0]",
                "l.ext.gain=gain[1][1]"
            ]
        );
    }

    #[test]
    fn enumerations_are_declared_types_with_their_items() {
        let md = source(&format!(
            "{HEAD}[[types]]\nname = 'Method'\nitems = [{{ name = 'a', value = 0 }}, {{ name = 'b', value = 1, description = 'the b one' }}]\n\
             [[variable]]\nname = 'method'\ncausality = 'parameter'\nvariability = 'fixed'\ntype = 'Enumeration'\ndeclared_type = 'Method'\nstart = 1\n"
        ))
        .unwrap();
        let v = &md.variables()[0];
        assert_eq!((v.min(), v.max(), v.start()), (Some(0.0), Some(1.0), Some(1.0)));
        assert_eq!(v.base_type(), Some(crate::BaseType::Integer));
        assert_eq!(v.item(1.0).map(|i| i.name.as_str()), Some("b"));
        assert!(v.item(2.0).is_none());
        let e = source(&format!(
            "{HEAD}[[types]]\nname = 'Method'\nitems = [{{ name = 'a', value = 0 }}, {{ name = 'b', value = 2 }}]\n\
             [[variable]]\nname = 'method'\ncausality = 'parameter'\nvariability = 'fixed'\ntype = 'Enumeration'\ndeclared_type = 'Method'\nstart = 1\n"
        ))
        .unwrap_err();
        assert!(e.0.contains("start 1 is not a value of Method"), "{e}");
    }

    #[test]
    fn bad_sources_are_named() {
        for (body, named) in [
            (
                "[[variable]]\nfor = ['legs']\nname = 'x.{legs}'\ntype = 'Real'",
                "no such list",
            ),
            ("[[variable]]\nname = 'x.{side}'\ntype = 'Real'", "{side}"),
            (
                "[[variable]]\nname = 'x'\ncausality = 'input'\ntype = 'Real'\nstart = true",
                "start is a number",
            ),
            ("[[variable]]\nname = 'x'\ncausality = 'input'", "needs a type"),
            (
                "[[variable]]\nname = 'x'\ncausality = 'input'\ntype = 'Real'\nstart = 0.0\nunit = 'kg'",
                "kg",
            ),
            (
                "[[variable]]\nname = 'x'\ncausality = 'sideways'\ntype = 'Real'",
                "sideways",
            ),
        ] {
            let e = source(&format!("{HEAD}{body}")).unwrap_err();
            assert!(e.0.contains(named), "{body}: {e}");
        }
    }
}
