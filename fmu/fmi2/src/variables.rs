//! The variable table generated from the model description, and the value store of an instance.

pub use fmi2_model_description::{BaseType, Causality, Variability};

/// One scalar variable, as generated from the model description (see `fmi2-model-description`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    /// Equals the variable's 0-based position (checked when the table is generated).
    pub vr: u32,
    pub base_type: BaseType,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value (Boolean: 0 or 1; 0 where the description has none).
    pub start: f64,
    /// Bounds (±∞ where the description has none).
    pub min: f64,
    pub max: f64,
}

/// What a model crate's generated code declares about itself.
#[derive(Debug)]
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub log_categories: &'static [&'static str],
    pub variables: &'static [Variable],
    /// The modelDescription.xml the FMU was built with: an archive holding another one (start
    /// values edited, as `gait pack` does for a scenario) has its start values read from it.
    pub model_description: &'static str,
    /// The FMI 3.0 description of the same variables (the FMU's FMI 3.0 archive holds it).
    pub model_description3: &'static str,
}

impl Variable {
    /// Why `x` cannot be this variable's value (as "is not …": not finite, not an integer for an
    /// Integer, not 0 or 1 for a Boolean, outside [min, max]), or `None`. One rule for a set call,
    /// an archive's start value and a restored state.
    pub fn refuses(&self, x: f64) -> Option<String> {
        if !x.is_finite() {
            return Some("is not a finite number".into());
        }
        match self.base_type {
            BaseType::Integer if x.fract() != 0.0 => return Some("is not an integer".into()),
            BaseType::Boolean if x != 0.0 && x != 1.0 => return Some("is not 0 or 1 (a Boolean)".into()),
            _ => {}
        }
        if x < self.min || x > self.max {
            return Some(format!("is outside its range [{}, {}]", self.min, self.max));
        }
        None
    }
}

impl ModelInfo {
    pub fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.variables.get(vr as usize)
    }
}

/// Values of every Real, Integer and Boolean variable of an instance, indexed by value reference.
/// Integers and Booleans are stored as exact f64 values. Models read inputs and parameters from
/// it and write their outputs into it; the FMI layer does all checking on the way in and out.
#[derive(Debug, PartialEq)]
pub struct Values {
    values: Vec<f64>,
}

// By hand for `clone_from`, which keeps the storage: a model that writes a step's outputs into
// a copy (to keep the last good ones when a step fails) needs no allocation per step.
impl Clone for Values {
    fn clone(&self) -> Self {
        Values {
            values: self.values.clone(),
        }
    }

    fn clone_from(&mut self, source: &Self) {
        self.values.clone_from(&source.values);
    }
}

impl Values {
    pub fn from_start(info: &ModelInfo) -> Self {
        Values {
            values: info.variables.iter().map(|v| v.start).collect(),
        }
    }

    pub(crate) fn from_vec(values: Vec<f64>) -> Self {
        Values { values }
    }

    pub(crate) fn as_slice(&self) -> &[f64] {
        &self.values
    }

    /// Whether every value is finite (checked without branching per value: a model may check
    /// all its values after every step).
    pub fn all_finite(&self) -> bool {
        self.values.iter().fold(true, |ok, x| ok & x.is_finite())
    }

    /// Value of a variable. Panics on a reference outside the table, which generated constants
    /// cannot produce.
    #[inline]
    pub fn get(&self, vr: u32) -> f64 {
        self.values[vr as usize]
    }

    #[inline]
    pub fn set(&mut self, vr: u32, value: f64) {
        self.values[vr as usize] = value;
    }

    /// A Boolean variable's value.
    #[inline]
    pub fn flag(&self, vr: u32) -> bool {
        self.values[vr as usize] != 0.0
    }

    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}
