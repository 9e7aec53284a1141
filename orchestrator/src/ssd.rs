//! The SSP 1.0 system structure (`SystemStructure.ssd`): components, their connectors and the
//! connections, read with serde. The project's wiring lives in one such file
//! (`system/SystemStructure.ssd`); the master and fmpy both run it.

use serde::Deserialize;
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Kind {
    Input,
    Output,
    Parameter,
    Other(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// e.g. `resources/cpg.fmu`
    pub source: String,
    pub connectors: Vec<(String, Kind)>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct SystemStructure {
    pub name: String,
    /// In the order of the file: Gauss–Seidel steps them in this order.
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
}

#[derive(Deserialize)]
struct XmlSsd {
    #[serde(rename = "@version")]
    version: String,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssd:System", alias = "System")]
    system: XmlSystem,
}

#[derive(Deserialize)]
struct XmlSystem {
    #[serde(rename = "ssd:Elements", alias = "Elements", default)]
    elements: XmlElements,
    #[serde(rename = "ssd:Connections", alias = "Connections", default)]
    connections: XmlConnections,
}

#[derive(Deserialize, Default)]
struct XmlElements {
    #[serde(rename = "ssd:Component", alias = "Component", default)]
    components: Vec<XmlComponent>,
}

#[derive(Deserialize)]
struct XmlComponent {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors", alias = "Connectors", default)]
    connectors: XmlConnectors,
}

#[derive(Deserialize, Default)]
struct XmlConnectors {
    #[serde(rename = "ssd:Connector", alias = "Connector", default)]
    connectors: Vec<XmlConnector>,
}

#[derive(Deserialize)]
struct XmlConnector {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: String,
}

#[derive(Deserialize, Default)]
struct XmlConnections {
    #[serde(rename = "ssd:Connection", alias = "Connection", default)]
    connections: Vec<XmlConnection>,
}

#[derive(Deserialize)]
struct XmlConnection {
    #[serde(rename = "@startElement")]
    start_element: String,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: String,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

impl SystemStructure {
    pub fn parse(xml: &str) -> Result<SystemStructure, String> {
        let x: XmlSsd = quick_xml::de::from_str(xml).map_err(|e| format!("not an SSP system structure: {e}"))?;
        if x.version != "1.0" {
            return Err(format!(
                "SSD version {:?}: only SSP 1.0 is supported (fmpy reads no other)",
                x.version
            ));
        }
        let components = x
            .system
            .elements
            .components
            .into_iter()
            .map(|c| Component {
                name: c.name,
                source: c.source,
                connectors: c
                    .connectors
                    .connectors
                    .into_iter()
                    .map(|k| {
                        let kind = match k.kind.as_str() {
                            "input" => Kind::Input,
                            "output" => Kind::Output,
                            "parameter" => Kind::Parameter,
                            other => Kind::Other(other.into()),
                        };
                        (k.name, kind)
                    })
                    .collect(),
            })
            .collect();
        let connections = x
            .system
            .connections
            .connections
            .into_iter()
            .map(|c| Connection {
                start_element: c.start_element,
                start_connector: c.start_connector,
                end_element: c.end_element,
                end_connector: c.end_connector,
            })
            .collect();
        Ok(SystemStructure {
            name: x.name,
            components,
            connections,
        })
    }

    pub fn read(path: &Path) -> Result<SystemStructure, String> {
        let xml = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
    }
}
