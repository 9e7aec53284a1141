//! SSP 1.0 parameter-set files (`.ssv`): named sets of parameter values, read and written with
//! serde. fmpy and other SSP tools read the same files.

use crate::values::Written;
use quick_xml::de::from_str;
use serde::{Deserialize, Serialize};
use std::path::Path;

const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// A named parameter set: (parameter name, value), in file order, each name once.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub values: Vec<(String, f64)>,
    /// how each of `values` was written (its SSV type and unit), in the same order: checked
    /// against the variable's type and unit when the set is applied ([`crate::values`])
    pub written: Vec<(Written, Option<String>)>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(rename = "ssv:ParameterSet")]
struct XmlSet {
    #[serde(rename = "@xmlns:ssv", default)]
    xmlns: String,
    #[serde(rename = "@version")]
    version: String,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Parameters", alias = "Parameters")]
    parameters: XmlParameters,
}

#[derive(Debug, Default, Serialize, Deserialize)]
struct XmlParameters {
    #[serde(rename = "ssv:Parameter", alias = "Parameter", default)]
    parameter: Vec<XmlParameter>,
}

#[derive(Debug, Serialize, Deserialize)]
struct XmlParameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(
        rename = "ssv:Real",
        alias = "Real",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    real: Option<XmlValue>,
    #[serde(
        rename = "ssv:Integer",
        alias = "Integer",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    integer: Option<XmlValue>,
    #[serde(
        rename = "ssv:Boolean",
        alias = "Boolean",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    boolean: Option<XmlBool>,
}

#[derive(Debug, Serialize, Deserialize)]
struct XmlValue {
    #[serde(rename = "@value")]
    value: f64,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
}

#[derive(Debug, Serialize, Deserialize)]
struct XmlBool {
    #[serde(rename = "@value")]
    value: bool,
}

impl ParameterSet {
    pub fn parse(xml: &str) -> Result<ParameterSet, String> {
        let set: XmlSet = from_str(xml).map_err(|e| format!("not an SSP parameter set: {e}"))?;
        let mut values: Vec<(String, f64)> = Vec::with_capacity(set.parameters.parameter.len());
        let mut written = Vec::with_capacity(values.capacity());
        for p in set.parameters.parameter {
            let (w, unit) = match (p.real, p.integer, p.boolean) {
                (Some(r), None, None) => (Written::Number(r.value), r.unit),
                (None, Some(i), None) => (Written::Integer(i.value), i.unit),
                (None, None, Some(b)) => (Written::Flag(b.value), None),
                _ => {
                    return Err(format!(
                        "parameter {:?} needs exactly one Real, Integer or Boolean value",
                        p.name
                    ))
                }
            };
            let v = w.number();
            if !v.is_finite() {
                return Err(format!("parameter {:?} has the value {v}, not a finite number", p.name));
            }
            if values.iter().any(|(n, _)| *n == p.name) {
                return Err(format!(
                    "parameter {:?} is given twice (a set names each parameter once)",
                    p.name
                ));
            }
            values.push((p.name, v));
            written.push((w, unit));
        }
        Ok(ParameterSet {
            name: set.name,
            values,
            written,
        })
    }

    /// A set of plain numbers (written as `ssv:Real` without units).
    pub fn of_numbers(name: &str, values: Vec<(String, f64)>) -> ParameterSet {
        let written = values.iter().map(|(_, v)| (Written::Number(*v), None)).collect();
        ParameterSet {
            name: name.into(),
            values,
            written,
        }
    }

    pub fn read(path: &Path) -> Result<ParameterSet, String> {
        let xml = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Values written with their SSV types (an Integer or Boolean as itself).
    pub fn typed(name: &str, values: Vec<(String, Written)>) -> ParameterSet {
        let (values, written) = values
            .into_iter()
            .map(|(n, w)| {
                let x = match w {
                    Written::Number(x) | Written::Integer(x) => x,
                    Written::Flag(b) => b as u8 as f64,
                };
                ((n, x), (w, None))
            })
            .unzip();
        ParameterSet {
            name: name.into(),
            values,
            written,
        }
    }

    /// The file's text: each value as it was written (`ssv:Integer`, `ssv:Boolean`, else
    /// `ssv:Real` with Rust's shortest exact form and its unit).
    pub fn to_xml(&self) -> String {
        let set = XmlSet {
            xmlns: NS_SSV.into(),
            version: "1.0".into(),
            name: self.name.clone(),
            parameters: XmlParameters {
                parameter: self
                    .values
                    .iter()
                    .zip(&self.written)
                    .map(|((n, v), (written, unit))| {
                        let (mut real, mut integer, mut boolean) = (None, None, None);
                        match written {
                            Written::Integer(_) => integer = Some(XmlValue { value: *v, unit: None }),
                            Written::Flag(b) => boolean = Some(XmlBool { value: *b }),
                            Written::Number(_) => {
                                real = Some(XmlValue {
                                    value: *v,
                                    unit: unit.clone(),
                                })
                            }
                        }
                        XmlParameter {
                            name: n.clone(),
                            real,
                            integer,
                            boolean,
                        }
                    })
                    .collect(),
            },
        };
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        set.serialize(ser).expect("serializing to a String cannot fail");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// Every parameter of a model description at its start value.
    pub fn defaults_of(md: &fmi2_model_description::ModelDescription, name: &str) -> ParameterSet {
        let values = md
            .variables()
            .iter()
            .filter(|v| v.causality == fmi2_model_description::Causality::Parameter)
            .filter_map(|v| v.start().map(|s| (v.name.clone(), s)))
            .collect();
        ParameterSet::of_numbers(name, values)
    }

    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|(n, _)| n == name).map(|(_, v)| *v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_exact() {
        let set = ParameterSet::of_numbers(
            "t",
            vec![("a.b".into(), 0.1), ("c".into(), -1e-300), ("d".into(), 738.8)],
        );
        let xml = set.to_xml();
        assert!(xml.contains("<ssv:Parameter name=\"a.b\">"), "{xml}");
        assert_eq!(ParameterSet::parse(&xml).unwrap(), set);
    }

    #[test]
    fn typed_values_are_written_as_their_types_and_read_back() {
        let set = ParameterSet::typed(
            "t",
            vec![
                ("n".into(), Written::Integer(3.0)),
                ("on".into(), Written::Flag(true)),
                ("x".into(), Written::Number(0.1)),
            ],
        );
        let xml = set.to_xml();
        for part in [
            r#"<ssv:Integer value="3"/>"#,
            r#"<ssv:Boolean value="true"/>"#,
            r#"<ssv:Real value="0.1"/>"#,
        ] {
            assert!(xml.contains(part), "{xml}");
        }
        assert_eq!(ParameterSet::parse(&xml).unwrap(), set);
    }

    #[test]
    fn reads_integer_and_boolean_and_names_bad_values() {
        let xml = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="x">
          <ssv:Parameters>
            <ssv:Parameter name="n"><ssv:Integer value="3"/></ssv:Parameter>
            <ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>"#;
        let set = ParameterSet::parse(xml).unwrap();
        assert_eq!(set.values, vec![("n".into(), 3.0), ("on".into(), 1.0)]);
        assert_eq!(set.written[0], (Written::Integer(3.0), None));
        assert_eq!(set.written[1], (Written::Flag(true), None));
        let bad = xml.replace(r#"<ssv:Integer value="3"/>"#, "");
        assert!(ParameterSet::parse(&bad).unwrap_err().contains("\"n\""));
    }

    #[test]
    fn a_name_given_twice_is_refused_and_units_are_kept() {
        let xml = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="x">
          <ssv:Parameters>
            <ssv:Parameter name="a"><ssv:Real value="30" unit="deg"/></ssv:Parameter>
            <ssv:Parameter name="a"><ssv:Real value="1"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>"#;
        let e = ParameterSet::parse(xml).unwrap_err();
        assert!(e.contains("\"a\" is given twice"), "{e}");
        let once = xml.replace(r#"<ssv:Parameter name="a"><ssv:Real value="1"/></ssv:Parameter>"#, "");
        let set = ParameterSet::parse(&once).unwrap();
        assert_eq!(set.written, vec![(Written::Number(30.0), Some("deg".to_string()))]);
    }
}
