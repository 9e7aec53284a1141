//! The FMI 2.0 `modelDescription.xml` as Rust data.
//!
//! The sources in `modelDescription/` (`<model>.toml`) are the single source of truth for
//! variable names, value references, defaults, ranges and units. This crate
//! - defines the enums every part of the project shares ([`Causality`], [`Variability`],
//!   [`Initial`], [`BaseType`]), always available, without XML dependencies;
//! - with the `schema` feature: parses a model description with serde ([`parse`]) and checks
//!   the project's rules ([`ModelDescription::validate`]);
//! - with the `xml` feature (default, and `schema`): expands a source into its
//!   `modelDescription.xml` ([`source::xml`]) and generates the Rust constants an FMU crate
//!   compiles against ([`codegen::generate`]), so names and references are never retyped by hand.

use serde::{Deserialize, Serialize};

#[cfg(feature = "xml")]
pub mod codegen;
#[cfg(feature = "schema")]
pub mod fmi3;
#[cfg(feature = "schema")]
mod schema;
#[cfg(feature = "xml")]
pub mod source;
#[cfg(feature = "schema")]
pub use schema::*;

/// FMI 2.0 causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    Independent,
}

/// FMI 2.0 variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The FMI 2.0 base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseType {
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}
