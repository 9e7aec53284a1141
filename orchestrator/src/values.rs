//! A value as a user wrote it (a scenario's `[set]`, `--set`, an `.ssv` entry) meeting the
//! variable it is for: its FMI type and its unit. Nothing is coerced silently: a Boolean takes
//! true/false (or 1/0), an Integer an integral number, a Real a number; a value in another unit
//! than the variable's is converted when both are units of the same quantity, and refused
//! otherwise.

use fmi2_model_description::{BaseType, ScalarVariable};

/// What was written, before it meets its variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// a number (`ssv:Real`, a TOML float, a number on the command line)
    Number(f64),
    /// an integer literal (`ssv:Integer`, a TOML integer)
    Integer(f64),
    /// `true`/`false` (`ssv:Boolean`, a TOML boolean)
    Flag(bool),
}

impl std::fmt::Display for Written {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Written::Number(x) | Written::Integer(x) => write!(f, "{x}"),
            Written::Flag(b) => write!(f, "{b}"),
        }
    }
}

impl Written {
    /// The number written, for sets whose variables are not known (Boolean as 1/0).
    pub fn number(self) -> f64 {
        match self {
            Written::Number(x) | Written::Integer(x) => x,
            Written::Flag(b) => b as u8 as f64,
        }
    }

    /// A command-line value: `true`/`false` or a finite number.
    pub fn parse(text: &str) -> Option<Written> {
        match text.trim() {
            "true" => Some(Written::Flag(true)),
            "false" => Some(Written::Flag(false)),
            x => x.parse::<f64>().ok().filter(|v| v.is_finite()).map(Written::Number),
        }
    }
}

/// Units the master converts between: (name, quantity, factor to the quantity's first unit).
/// FMI 2.0 unit definitions would allow any; these are the ones this project's variables use
/// and their common alternatives.
const UNITS: &[(&str, &str, f64)] = &[
    ("rad", "angle", 1.0),
    ("deg", "angle", std::f64::consts::PI / 180.0),
    ("rad/s", "angular speed", 1.0),
    ("deg/s", "angular speed", std::f64::consts::PI / 180.0),
    ("m", "length", 1.0),
    ("cm", "length", 0.01),
    ("mm", "length", 0.001),
    ("s", "time", 1.0),
    ("ms", "time", 0.001),
    ("m/s", "speed", 1.0),
    ("N", "force", 1.0),
    ("kN", "force", 1000.0),
    ("Hz", "frequency", 1.0),
    ("kg", "mass", 1.0),
];

fn unit(name: &str) -> Option<(&'static str, f64)> {
    UNITS.iter().find(|u| u.0 == name).map(|u| (u.1, u.2))
}

/// The value `written` (in `unit`, if one was given) as the variable `var` takes it, or an error
/// that names `what` (where it was written), the value and the reason.
pub fn for_variable(
    what: &str,
    written: Written,
    unit_written: Option<&str>,
    var: &ScalarVariable,
) -> Result<f64, String> {
    let name = &var.name;
    let ty = var.base_type();
    let value = match (ty, written) {
        (Some(BaseType::Real), Written::Number(x) | Written::Integer(x)) => x,
        (Some(BaseType::Real), Written::Flag(b)) => {
            return Err(format!("{what}: {name} is a Real, and {b} is not a number"));
        }
        (Some(BaseType::Integer), Written::Number(x) | Written::Integer(x)) => {
            if x.fract() != 0.0 || x < i32::MIN as f64 || x > i32::MAX as f64 {
                return Err(format!("{what}: {name} is an Integer, and {x} is not a 32-bit integer"));
            }
            // an enumeration takes the value of one of its items
            if let Some(e) = &var.enumeration {
                if var.item(x).is_none() {
                    let items: Vec<String> = var.items.iter().map(|i| format!("{} ({})", i.value, i.name)).collect();
                    return Err(format!(
                        "{what}: {name} is an enumeration {}, and {x} is none of its values: {}",
                        e.declared_type,
                        items.join(", ")
                    ));
                }
            }
            x
        }
        (Some(BaseType::Integer), Written::Flag(b)) => {
            return Err(format!("{what}: {name} is an Integer, and {b} is not a number"));
        }
        (Some(BaseType::Boolean), Written::Flag(b)) => b as u8 as f64,
        // gait optimize writes a scenario's Booleans into best.ssv as 1/0
        (Some(BaseType::Boolean), Written::Number(x) | Written::Integer(x)) if x == 0.0 || x == 1.0 => x,
        (Some(BaseType::Boolean), w) => {
            return Err(format!("{what}: {name} is a Boolean: true/false or 1/0, not {w}"));
        }
        (other, _) => {
            return Err(format!(
                "{what}: {name} is {}: only Real, Integer and Boolean variables can be set",
                other.map_or("of no known type".to_string(), |t| format!("{t:?}"))
            ));
        }
    };
    let Some(given) = unit_written else {
        return Ok(value);
    };
    let own = var.unit();
    if own == Some(given) {
        return Ok(value);
    }
    let Some(own) = own else {
        return Err(format!(
            "{what}: {name} has no unit, but the value is given in {given:?}"
        ));
    };
    match (unit(given), unit(own)) {
        (Some((q1, f1)), Some((q2, f2))) if q1 == q2 => Ok(value * f1 / f2),
        (Some((q1, _)), Some((q2, _))) => Err(format!(
            "{what}: {name} is in {own:?} ({q2}); a value in {given:?} ({q1}) cannot be converted"
        )),
        _ => Err(format!(
            "{what}: {name} is in {own:?}; the unit {given:?} is not one the master converts from (known: {})",
            UNITS.iter().map(|u| u.0).collect::<Vec<_>>().join(", ")
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variable(xml_type: &str) -> ScalarVariable {
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g"><CoSimulation modelIdentifier="m"/>
            <UnitDefinitions><Unit name="rad"/><Unit name="m"/></UnitDefinitions>
            <ModelVariables><ScalarVariable name="x" valueReference="0" causality="parameter" variability="fixed">{xml_type}</ScalarVariable></ModelVariables>
            <ModelStructure/></fmiModelDescription>"#
        );
        fmi2_model_description::parse(&xml).unwrap().variables()[0].clone()
    }

    #[test]
    fn each_type_takes_its_own_values_only() {
        let real = variable(r#"<Real start="0"/>"#);
        let int = variable(r#"<Integer start="0"/>"#);
        let flag = variable(r#"<Boolean start="false"/>"#);
        assert_eq!(for_variable("t", Written::Number(2.5), None, &real), Ok(2.5));
        assert_eq!(for_variable("t", Written::Integer(3.0), None, &real), Ok(3.0));
        assert_eq!(for_variable("t", Written::Number(3.0), None, &int), Ok(3.0));
        assert_eq!(for_variable("t", Written::Flag(true), None, &flag), Ok(1.0));
        assert_eq!(for_variable("t", Written::Number(0.0), None, &flag), Ok(0.0));
        for (w, v, named) in [
            (Written::Flag(true), &real, "is a Real"),
            (Written::Number(2.5), &int, "not a 32-bit integer"),
            (Written::Number(1e10), &int, "not a 32-bit integer"),
            (Written::Flag(false), &int, "is an Integer"),
            (Written::Number(2.5), &flag, "true/false or 1/0"),
        ] {
            let e = for_variable("--set", w, None, v).unwrap_err();
            assert!(e.contains(named) && e.starts_with("--set: x"), "{w}: {e}");
        }
    }

    #[test]
    fn an_enumeration_takes_its_items_values_only() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g"><CoSimulation modelIdentifier="m"/>
            <TypeDefinitions><SimpleType name="Law"><Enumeration><Item name="stribeck" value="0"/><Item name="bristle" value="1"/></Enumeration></SimpleType></TypeDefinitions>
            <ModelVariables><ScalarVariable name="x" valueReference="0" causality="parameter" variability="fixed"><Enumeration declaredType="Law" start="1"/></ScalarVariable></ModelVariables>
            <ModelStructure/></fmiModelDescription>"#;
        let law = fmi2_model_description::parse(xml).unwrap().variables()[0].clone();
        assert_eq!(for_variable("t", Written::Integer(0.0), None, &law), Ok(0.0));
        let e = for_variable("--set", Written::Integer(2.0), None, &law).unwrap_err();
        assert!(
            e.contains("enumeration Law") && e.contains("0 (stribeck), 1 (bristle)"),
            "{e}"
        );
    }

    #[test]
    fn units_convert_within_a_quantity_and_are_refused_across() {
        let angle = variable(r#"<Real unit="rad" start="0"/>"#);
        let x = for_variable("t", Written::Number(90.0), Some("deg"), &angle).unwrap();
        assert!((x - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(for_variable("t", Written::Number(0.3), Some("rad"), &angle), Ok(0.3));
        let e = for_variable("t", Written::Number(1.0), Some("m"), &angle).unwrap_err();
        assert!(e.contains("cannot be converted"), "{e}");
        let e = for_variable("t", Written::Number(1.0), Some("furlong"), &angle).unwrap_err();
        assert!(e.contains("\"furlong\""), "{e}");
        let plain = variable(r#"<Real start="0"/>"#);
        assert!(for_variable("t", Written::Number(1.0), Some("deg"), &plain)
            .unwrap_err()
            .contains("has no unit"));
    }
}
