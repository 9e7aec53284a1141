//! A system ready to run: the SSD's components loaded as FMUs and its connections resolved to
//! value references, every endpoint checked (exists, causality, type) with an error that names it.
//! Variables are found by name and then addressed by their value reference, never by their
//! position in the model description (FMI 2.0 does not tie the two).

use crate::fmu::Fmu;
use crate::ssd::{Kind, SystemStructure};
use fmi2_model_description::{BaseType, Causality, ScalarVariable};
use std::path::{Path, PathBuf};

/// One connection, resolved: output of `from` → input of `to`, both of type `ty`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Link {
    pub from: usize,
    pub from_vr: u32,
    pub to: usize,
    pub to_vr: u32,
    pub ty: Port,
}

/// How the master moves a value: every Real, Integer, Boolean and Enumeration variable can be
/// recorded and connected (as an f64: exact for 32-bit integers); Strings cannot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Port {
    Real,
    /// Integer and Enumeration (an enumeration is an Integer to the FMI 2.0 API)
    Integer,
    Boolean,
}

impl Port {
    pub fn of(v: &ScalarVariable) -> Option<Port> {
        Port::of_type(v.base_type()?)
    }

    pub fn of_type(t: BaseType) -> Option<Port> {
        match t {
            BaseType::Real => Some(Port::Real),
            BaseType::Integer => Some(Port::Integer),
            BaseType::Boolean => Some(Port::Boolean),
            BaseType::String => None,
        }
    }
}

pub struct LoadedComponent {
    pub name: String,
    pub fmu: Fmu,
}

pub struct System {
    pub name: String,
    pub components: Vec<LoadedComponent>,
    pub links: Vec<Link>,
}

/// Where a component's FMU is: `resources/x.fmu` in the SSD → `<fmu_dir>/x.fmu`.
pub fn fmu_file(source: &str, fmu_dir: &Path) -> PathBuf {
    let file = Path::new(source)
        .file_name()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(source));
    fmu_dir.join(file)
}

impl System {
    pub fn load(ssd: &SystemStructure, fmu_dir: &Path) -> Result<System, String> {
        let mut components = Vec::new();
        for c in &ssd.components {
            let path = fmu_file(&c.source, fmu_dir);
            if !path.exists() {
                return Err(format!(
                    "component {:?}: FMU {} is missing (source {:?}; build it with `cargo xtask package`)",
                    c.name,
                    path.display(),
                    c.source
                ));
            }
            let fmu = Fmu::load(&path).map_err(|e| format!("component {:?}: {e}", c.name))?;
            components.push(LoadedComponent {
                name: c.name.clone(),
                fmu,
            });
        }
        let index = |name: &str| components.iter().position(|c| c.name == name);
        let mut links = Vec::new();
        for k in &ssd.connections {
            let what = format!(
                "connection {}.{} → {}.{}",
                k.start_element, k.start_connector, k.end_element, k.end_connector
            );
            let from = index(&k.start_element).ok_or_else(|| format!("{what}: no component {:?}", k.start_element))?;
            let to = index(&k.end_element).ok_or_else(|| format!("{what}: no component {:?}", k.end_element))?;
            let declared = |comp: usize, conn: &str| {
                ssd.components[comp]
                    .connectors
                    .iter()
                    .find(|(n, _)| n == conn)
                    .map(|(_, k)| k.clone())
            };
            let check = |comp: usize, conn: &str, want: Causality, kind: Kind| -> Result<(u32, BaseType), String> {
                let c = &components[comp];
                let v = c
                    .fmu
                    .description()
                    .variable(conn)
                    .ok_or_else(|| format!("{what}: FMU of {:?} has no variable {conn:?}", c.name))?;
                if v.causality != want {
                    return Err(format!(
                        "{what}: {}.{conn} has causality {:?}, a connection needs {want:?}",
                        c.name, v.causality
                    ));
                }
                let ty = match v.base_type() {
                    Some(t) if Port::of(v).is_some() => t,
                    other => {
                        return Err(format!(
                            "{what}: {}.{conn} is {}: only Real, Integer, Boolean and Enumeration \
                             variables can be connected",
                            c.name,
                            other.map_or("of no type", |t| t.name())
                        ))
                    }
                };
                match declared(comp, conn) {
                    Some(k) if k == kind => Ok((v.value_reference, ty)),
                    Some(k) => Err(format!(
                        "{what}: connector {}.{conn} is declared {k:?}, expected {kind:?}",
                        c.name
                    )),
                    None => Err(format!("{what}: component {:?} declares no connector {conn:?}", c.name)),
                }
            };
            let (from_vr, from_ty) = check(from, &k.start_connector, Causality::Output, Kind::Output)?;
            let (to_vr, to_ty) = check(to, &k.end_connector, Causality::Input, Kind::Input)?;
            if from_ty != to_ty {
                return Err(format!(
                    "{what}: types differ: {}.{} is {}, {}.{} is {}",
                    k.start_element,
                    k.start_connector,
                    from_ty.name(),
                    k.end_element,
                    k.end_connector,
                    to_ty.name()
                ));
            }
            let ty = Port::of_type(to_ty).expect("checked above");
            if links.iter().any(|l: &Link| l.to == to && l.to_vr == to_vr) {
                return Err(format!("{what}: the input is already connected"));
            }
            links.push(Link {
                from,
                from_vr,
                to,
                to_vr,
                ty,
            });
        }
        Ok(System {
            name: ssd.name.clone(),
            components,
            links,
        })
    }

    pub fn component(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// `component.variable` → (component, its variable), or an error naming what is unknown.
    pub fn resolve(&self, path: &str) -> Result<(usize, &ScalarVariable), String> {
        let (comp, var) = path
            .split_once('.')
            .ok_or_else(|| format!("{path:?}: expected <component>.<variable>"))?;
        let c = self.component(comp).ok_or_else(|| {
            let names: Vec<&str> = self.components.iter().map(|c| c.name.as_str()).collect();
            format!("{path:?}: no component {comp:?} (the system has {names:?})")
        })?;
        let v = self.components[c]
            .fmu
            .description()
            .variable(var)
            .ok_or_else(|| format!("{path:?}: component {comp:?} has no variable {var:?}"))?;
        Ok((c, v))
    }
}
