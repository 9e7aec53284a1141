//! SSP 1.0 archives other tools run: `gait.ssp` (the system structure and its FMUs, as they
//! are) and a scenario's archive (`gait pack SCENARIO`): the same system with the scenario's
//! parameter sets and values and its schedules, so that fmpy's `simulate_ssp`, libcosim or any
//! SSP tool runs the experiment itself.
//!
//! A scenario's archive holds, for each component, a copy of its FMU whose modelDescription.xml
//! carries the scenario's values as start values (the FMUs of this project start from the
//! description in their archive, `fmi2-export`'s `start_values`; fmpy's `simulate_ssp` applies
//! no parameter bindings) and the same values as an SSV file bound to the component (the SSP
//! way, for tools that apply bindings). The schedules (θMLR, pushes) become tables of a
//! `schedule` component (`schedule.fmu`) wired to the inputs they drive, listed last so that
//! under Gauss–Seidel its outputs reach the others one step later, at the value of their step's
//! start, as the master's own schedules do. Only standard SSP 1.0 elements are written.

use crate::episode::settings;
use crate::fmu::Fmu;
use crate::install::Setup;
use crate::scenario::{Scenario, ScheduleKind};
use crate::ssd::{Kind, SystemStructure};
use crate::ssv::ParameterSet;
use crate::system::{fmu_file, System};
use crate::values::Written;
use fmi2_model_description::{BaseType, Causality, ScalarVariable};
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::Path;

/// The component a scenario's schedules become, and the FMU it is.
pub const SCHEDULE_COMPONENT: &str = "schedule";
const SCHEDULE_FMU: &str = "schedule.fmu";
/// `schedule.fmu`'s outputs, and points per output.
const SCHEDULE_CHANNELS: usize = 8;
const SCHEDULE_POINTS: usize = 16;

/// A connection: (start element, start connector, end element, end connector).
type Wire = (String, String, String, String);

const SSD_NS: &str = r#"xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription""#;

/// Pack the system structure and its FMUs as they are.
pub fn pack(ssd_path: &Path, fmu_dir: &Path, out: &Path) -> Result<(), String> {
    let ssd = SystemStructure::read(ssd_path)?;
    let xml = std::fs::read(ssd_path).map_err(|e| format!("cannot read {}: {e}", ssd_path.display()))?;
    let mut entries = vec![("SystemStructure.ssd".to_string(), xml)];
    for c in &ssd.components {
        let path = fmu_file(&c.source, fmu_dir);
        let bytes = std::fs::read(&path).map_err(|e| {
            format!(
                "component {:?}: cannot read {} ({e}); build it with `cargo xtask package`",
                c.name,
                path.display()
            )
        })?;
        entries.push((c.source.clone(), bytes));
    }
    write_zip(out, &entries)
}

/// One component of a scenario's archive: its name, FMU bytes and description, connectors,
/// and the values the scenario gives it.
struct Packed {
    name: String,
    fmu: Vec<u8>,
    description: fmi2_model_description::ModelDescription,
    connectors: Vec<(String, Kind)>,
    values: Vec<(String, Written)>,
}

/// Pack `scenario` on `setup`'s system: every value and schedule travels in the archive. The
/// outputs named in `record` (`component.variable`) are listed as connectors too, so that a
/// tool recording connectors (fmpy records nothing else) records them.
pub fn pack_scenario(scenario: &Scenario, setup: &Setup, record: &[String], out: &Path) -> Result<(), String> {
    let (ssd_path, fmu_dir) = (setup.system_file()?, setup.fmus()?);
    let ssd = SystemStructure::read(&ssd_path)?;
    let system = System::load(&ssd, &fmu_dir)?;
    if system.component(SCHEDULE_COMPONENT).is_some() {
        return Err(format!(
            "the system has a component {SCHEDULE_COMPONENT:?}: the packed schedules need that name"
        ));
    }
    let given = settings(&system, scenario)?;
    let mut components = Vec::new();
    for (c, (loaded, declared)) in system.components.iter().zip(&ssd.components).enumerate() {
        let path = fmu_file(&declared.source, &fmu_dir);
        let fmu = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let mut values = Vec::new();
        for (_, name, x) in given.iter().filter(|s| s.0 == c) {
            let v = loaded.fmu.variable(name).map_err(|e| e.to_string())?;
            values.push((name.clone(), written_as(v, *x)));
        }
        components.push(Packed {
            name: loaded.name.clone(),
            fmu,
            description: loaded.fmu.description().clone(),
            connectors: declared.connectors.clone(),
            values,
        });
    }
    for path in record {
        let (c, v) = system.resolve(path)?;
        if v.causality != Causality::Output {
            return Err(format!("--record {path}: not an output (causality {:?})", v.causality));
        }
        let connectors = &mut components[c].connectors;
        if !connectors.iter().any(|(n, _)| n == &v.name) {
            connectors.push((v.name.clone(), Kind::Output));
        }
    }
    let mut connections: Vec<Wire> = ssd
        .connections
        .iter()
        .map(|k| {
            (
                k.start_element.clone(),
                k.start_connector.clone(),
                k.end_element.clone(),
                k.end_connector.clone(),
            )
        })
        .collect();
    if !scenario.schedules.is_empty() {
        let (packed, wires) = schedule_component(scenario, &system, &fmu_dir)?;
        components.push(packed);
        // a scheduled input is a connector of its component now
        for (_, _, to, input) in &wires {
            let c = system.component(to).expect("resolved");
            if !components[c].connectors.iter().any(|(n, _)| n == input) {
                components[c].connectors.push((input.clone(), Kind::Input));
            }
        }
        connections.extend(wires);
    }
    let mut entries = vec![(
        "SystemStructure.ssd".to_string(),
        ssd_xml(scenario, &ssd.name, &components, &connections).into_bytes(),
    )];
    for p in &components {
        let starts: BTreeMap<&str, String> = p.values.iter().map(|(n, w)| (n.as_str(), start_text(w))).collect();
        let fmu = with_start_values(&p.fmu, &starts).map_err(|e| format!("component {:?}: {e}", p.name))?;
        entries.push((format!("resources/{}.fmu", p.name), fmu));
        let set = ParameterSet::typed(&format!("{} {}", scenario.name, p.name), p.values.clone());
        entries.push((format!("resources/{}.ssv", p.name), set.to_xml().into_bytes()));
    }
    write_zip(out, &entries)
}

/// A value as its variable's type writes it.
fn written_as(v: &ScalarVariable, x: f64) -> Written {
    match v.base_type() {
        Some(BaseType::Integer) => Written::Integer(x),
        Some(BaseType::Boolean) => Written::Flag(x != 0.0),
        _ => Written::Number(x),
    }
}

/// A start attribute's text: Rust's shortest exact form for a Real.
fn start_text(w: &Written) -> String {
    match w {
        Written::Number(x) => format!("{x:?}"),
        Written::Integer(x) => format!("{}", *x as i64),
        Written::Flag(b) => b.to_string(),
    }
}

/// The `schedule` component: one table per schedule, and its wires to the scheduled inputs.
fn schedule_component(scenario: &Scenario, system: &System, fmu_dir: &Path) -> Result<(Packed, Vec<Wire>), String> {
    let path = fmu_dir.join(SCHEDULE_FMU);
    let fmu = Fmu::load(&path).map_err(|e| format!("the schedules need {SCHEDULE_FMU}: {e}"))?;
    if scenario.schedules.len() > SCHEDULE_CHANNELS {
        return Err(format!(
            "scenario {:?} has {} schedules; a packed scenario carries at most {SCHEDULE_CHANNELS}",
            scenario.name,
            scenario.schedules.len()
        ));
    }
    let mut values = Vec::new();
    let mut connectors = Vec::new();
    let mut wires = Vec::new();
    for (i, s) in scenario.schedules.iter().enumerate() {
        let channel = i + 1;
        if s.points.len() > SCHEDULE_POINTS {
            return Err(format!(
                "schedule of {}: {} points; a packed schedule carries at most {SCHEDULE_POINTS}",
                s.variable,
                s.points.len()
            ));
        }
        let (c, v) = system.resolve(&s.variable)?;
        if v.causality != Causality::Input || v.base_type() != Some(BaseType::Real) {
            return Err(format!(
                "schedule of {}: a packed schedule drives a Real input",
                s.variable
            ));
        }
        if system.links.iter().any(|l| l.to == c && l.to_vr == v.value_reference) {
            return Err(format!("schedule of {}: the input is already connected", s.variable));
        }
        let linear = s.kind == ScheduleKind::PiecewiseLinear;
        values.push((format!("table{channel}.linear"), Written::Flag(linear)));
        values.push((
            format!("table{channel}.points"),
            Written::Integer(s.points.len() as f64),
        ));
        for (k, &(t, x)) in s.points.iter().enumerate() {
            values.push((format!("table{channel}.t{}", k + 1), Written::Number(t)));
            values.push((format!("table{channel}.v{}", k + 1), Written::Number(x)));
        }
        let output = format!("y{channel}");
        connectors.push((output.clone(), Kind::Output));
        wires.push((
            SCHEDULE_COMPONENT.to_string(),
            output,
            system.components[c].name.clone(),
            v.name.clone(),
        ));
    }
    let packed = Packed {
        name: SCHEDULE_COMPONENT.into(),
        fmu: std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?,
        description: fmu.description().clone(),
        connectors,
        values,
    };
    Ok((packed, wires))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The scenario's system structure: every component with its connectors (typed from its FMU)
/// and its parameter binding, the connections, and the scenario's start and stop time.
fn ssd_xml(scenario: &Scenario, system: &str, components: &[Packed], connections: &[Wire]) -> String {
    let mut x = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription {SSD_NS} version=\"1.0\" name=\"{}\">\n",
        escape(&scenario.name)
    );
    x += &format!("  <ssd:System name=\"{}\">\n    <ssd:Elements>\n", escape(system));
    for p in components {
        x += &format!(
            "      <ssd:Component name=\"{0}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{0}.fmu\">\n        <ssd:Connectors>\n",
            escape(&p.name)
        );
        for (name, kind) in &p.connectors {
            let kind = match kind {
                Kind::Input => "input",
                Kind::Output => "output",
                Kind::Parameter => "parameter",
                Kind::Other(k) => k.as_str(),
            };
            let ty = match p.description.variable(name).and_then(|v| v.base_type()) {
                Some(BaseType::Integer) => "Integer",
                Some(BaseType::Boolean) => "Boolean",
                Some(BaseType::String) => "String",
                _ => "Real",
            };
            x += &format!(
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{ty}/></ssd:Connector>\n",
                escape(name)
            );
        }
        x += "        </ssd:Connectors>\n";
        x += &format!(
            "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding source=\"resources/{}.ssv\"/>\n        </ssd:ParameterBindings>\n",
            escape(&p.name)
        );
        x += "      </ssd:Component>\n";
    }
    x += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for (a, ac, b, bc) in connections {
        x += &format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            escape(a),
            escape(ac),
            escape(b),
            escape(bc)
        );
    }
    x += "    </ssd:Connections>\n  </ssd:System>\n";
    x += &format!(
        "  <ssd:DefaultExperiment startTime=\"{:?}\" stopTime=\"{:?}\"/>\n</ssd:SystemStructureDescription>\n",
        scenario.start,
        scenario.start + scenario.duration
    );
    x
}

/// An FMU archive with the start values of the named variables replaced (or given) in its
/// modelDescription.xml; every other entry copied as it is. Every name must be found.
pub fn with_start_values(fmu: &[u8], starts: &BTreeMap<&str, String>) -> Result<Vec<u8>, String> {
    with_description(fmu, |xml| description_with_starts(xml, starts))
}

/// An FMU archive with its modelDescription.xml replaced by `edit` of it; every other entry
/// copied as it is (not recompressed).
pub fn with_description(fmu: &[u8], edit: impl FnOnce(&str) -> Result<String, String>) -> Result<Vec<u8>, String> {
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(fmu)).map_err(|e| format!("not an FMU: {e}"))?;
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let z = |e: zip::result::ZipError| format!("rewriting the FMU: {e}");
    let mut edit = Some(edit);
    for i in 0..archive.len() {
        let entry = archive.by_index(i).map_err(z)?;
        if entry.name() != "modelDescription.xml" {
            out.raw_copy_file(entry).map_err(z)?;
            continue;
        }
        let mut xml = String::new();
        let name = entry.name().to_string();
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default());
        { entry }
            .read_to_string(&mut xml)
            .map_err(|e| format!("modelDescription.xml: {e}"))?;
        let edit = edit.take().ok_or("the FMU holds two modelDescription.xml")?;
        let edited = edit(&xml)?;
        out.start_file(name, options).map_err(z)?;
        out.write_all(edited.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(out.finish().map_err(z)?.into_inner())
}

/// A model description with start values replaced, everything else as it was.
fn description_with_starts(xml: &str, starts: &BTreeMap<&str, String>) -> Result<String, String> {
    use quick_xml::events::{BytesStart, Event};
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut writer = quick_xml::Writer::new(Vec::new());
    let bad = |e: quick_xml::Error| format!("modelDescription.xml: {e}");
    let mut current: Option<String> = None;
    let mut done = std::collections::BTreeSet::new();
    let type_element = |n: &[u8]| matches!(n, b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration");
    loop {
        let event = reader.read_event().map_err(bad)?;
        match event {
            Event::Eof => break,
            Event::Start(ref e) if e.name().as_ref() == b"ScalarVariable" => {
                current = e
                    .try_get_attribute("name")
                    .ok()
                    .flatten()
                    .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
                    .filter(|n| starts.contains_key(n.as_str()));
                writer.write_event(event.borrow()).map_err(|e| e.to_string())?;
            }
            Event::End(ref e) if e.name().as_ref() == b"ScalarVariable" => {
                current = None;
                writer.write_event(event.borrow()).map_err(|e| e.to_string())?;
            }
            Event::Start(ref e) | Event::Empty(ref e) if current.is_some() && type_element(e.name().as_ref()) => {
                let name = current.take().expect("checked");
                let value = &starts[name.as_str()];
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                let mut edited = BytesStart::new(tag);
                for a in e.attributes() {
                    let a = a.map_err(|e| format!("modelDescription.xml: {e}"))?;
                    if a.key.as_ref() != b"start" {
                        edited.push_attribute(a);
                    }
                }
                edited.push_attribute(("start", value.as_str()));
                let out = match event {
                    Event::Start(_) => Event::Start(edited),
                    _ => Event::Empty(edited),
                };
                writer.write_event(out).map_err(|e| e.to_string())?;
                done.insert(name);
            }
            other => writer.write_event(other).map_err(|e| e.to_string())?,
        }
    }
    if let Some(missing) = starts.keys().find(|n| !done.contains(**n)) {
        return Err(format!("modelDescription.xml has no variable {missing:?}"));
    }
    String::from_utf8(writer.into_inner()).map_err(|e| e.to_string())
}

/// Write `entries` (name, bytes) as a zip: FMUs stored (they are zips already), the rest
/// deflated, fixed timestamps (the same input gives the same archive), through a temporary
/// file so that a failure leaves no partial archive.
fn write_zip(out: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = out.with_extension("ssp.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let z = |e: zip::result::ZipError| format!("writing {}: {e}", tmp.display());
    for (name, bytes) in entries {
        let stored = name.ends_with(".fmu");
        let o = if stored {
            opts.compression_method(zip::CompressionMethod::Stored)
        } else {
            opts
        };
        zip.start_file(name.as_str(), o).map_err(z)?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(z)?;
    std::fs::rename(&tmp, out).map_err(|e| format!("cannot write {}: {e}", out.display()))
}
