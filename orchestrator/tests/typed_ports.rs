//! The master on FMUs it did not shape: Integer and Boolean ports recorded and connected by type,
//! variables found by value reference whatever their order in the model description (the
//! project's `counter.fmu`, and a copy of it that lists its variables in reverse), systems
//! without the gait's body run without its reference data, and an FMI 3.0 FMU named as such.

use orchestrator::install::Setup;
use orchestrator::master::{InitialInputs, Master, MasterConfig};
use orchestrator::run::{run, RunOptions};
use orchestrator::scenario::{Scenario, Scheme};
use orchestrator::signals::Signals;
use orchestrator::ssd::SystemStructure;
use orchestrator::system::System;
use std::path::Path;

mod common;
use common::{fmu_dir, root};

/// Rewrite an FMU's archive with its model description changed by `edit`.
fn rewrite_fmu(from: &Path, to: &Path, edit: impl Fn(&str) -> String) {
    let bytes = std::fs::read(from).unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask package`)", from.display()));
    let edited = orchestrator::ssp::with_description(&bytes, |xml| Ok(edit(xml))).unwrap();
    std::fs::write(to, edited).unwrap();
}

/// The same model description with its variables listed in reverse order (value references
/// kept, the model structure's 1-based indices renumbered), as other exporters may list them.
fn reversed_variables(xml: &str) -> String {
    let lines: Vec<&str> = xml.lines().collect();
    let is_var = |l: &&str| l.contains("<ScalarVariable");
    let vars: Vec<&str> = lines.iter().copied().filter(is_var).collect();
    let n = vars.len();
    assert!(n > 1);
    let mut reversed = vars.iter().rev();
    let renumber = |line: &str| -> String {
        let Some(at) = line.find("index=\"") else {
            return line.to_string();
        };
        let start = at + "index=\"".len();
        let end = start + line[start..].find('"').unwrap();
        let k: usize = line[start..end].parse().unwrap();
        format!("{}{}{}", &line[..start], n + 1 - k, &line[end..])
    };
    lines
        .iter()
        .map(|l| {
            if is_var(l) {
                reversed.next().unwrap().to_string()
            } else if l.contains("<Unknown") {
                assert!(
                    !l.contains("dependencies=\"") || l.contains("dependencies=\"\""),
                    "renumber dependencies too: {l}"
                );
                renumber(l)
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// A folder with `counter.fmu` as built, or with its variables listed in reverse.
fn counter_dir(reverse: bool) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let built = fmu_dir().join("counter.fmu");
    let into = dir.path().join("counter.fmu");
    if reverse {
        rewrite_fmu(&built, &into, reversed_variables);
    } else {
        std::fs::copy(&built, &into).unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask package`)", built.display()));
    }
    dir
}

/// a → b: count → increment (Integer), odd → enabled (Boolean), total → level (Real).
const SSD: &str = r#"<?xml version="1.0"?><ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="counters">
    <ssd:System name="counters"><ssd:Elements>
    <ssd:Component name="a" source="resources/counter.fmu"><ssd:Connectors>
      <ssd:Connector name="count" kind="output"><ssc:Integer/></ssd:Connector>
      <ssd:Connector name="odd" kind="output"><ssc:Boolean/></ssd:Connector>
      <ssd:Connector name="total" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>
    <ssd:Component name="b" source="resources/counter.fmu"><ssd:Connectors>
      <ssd:Connector name="increment" kind="input"><ssc:Integer/></ssd:Connector>
      <ssd:Connector name="enabled" kind="input"><ssc:Boolean/></ssd:Connector>
      <ssd:Connector name="level" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>
    </ssd:Elements><ssd:Connections>
    <ssd:Connection startElement="a" startConnector="count" endElement="b" endConnector="increment"/>
    <ssd:Connection startElement="a" startConnector="odd" endElement="b" endConnector="enabled"/>
    <ssd:Connection startElement="a" startConnector="total" endElement="b" endConnector="level"/>
    </ssd:Connections></ssd:System></ssd:SystemStructureDescription>"#;

const STEPS: usize = 12;
const H: f64 = 0.125;

/// Every output of both counters, by name, at every step (the initial point first).
fn run_counters(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let system = System::load(&SystemStructure::parse(SSD).unwrap(), dir).unwrap();
    let (a, b) = (system.component("a").unwrap(), system.component("b").unwrap());
    let settings = vec![
        (a, "start_count".to_string(), 3.0),
        (a, "level".to_string(), 2.0),
        (b, "scale".to_string(), 0.5),
    ];
    let config = MasterConfig {
        start: 0.0,
        step: H,
        stop: None,
        scheme: Scheme::GaussSeidel,
        initial_inputs: InitialInputs::FromOutputs,
    };
    let mut m = Master::new(system, &settings, &[], config).unwrap();
    let names: Vec<String> = (0..2).flat_map(|c| m.output_names(c)).collect();
    let row = |m: &Master| (0..2).flat_map(|c| m.outputs(c).to_vec()).collect::<Vec<f64>>();
    let mut rows = vec![row(&m)];
    for _ in 0..STEPS {
        m.step().unwrap();
        rows.push(row(&m));
    }
    (names, rows)
}

/// The same two counters by hand, Gauss–Seidel in the order a, b: per step
/// (a.count, a.odd, a.total, b.count, b.odd, b.total).
fn expected() -> Vec<[f64; 6]> {
    let (mut a_count, mut a_total) = (3i64, 0.0);
    let (mut b_count, mut b_total) = (0i64, 0.0);
    let odd = |c: i64| (c % 2 == 1) as u8 as f64;
    let mut out = vec![[a_count as f64, odd(a_count), 0.0, 0.0, 0.0, 0.0]];
    for _ in 0..STEPS {
        a_count += 1;
        a_total += 2.0 * H;
        // b sees the values a has just made
        if a_count % 2 == 1 {
            b_count += a_count;
        }
        b_total += 0.5 * a_total * H;
        out.push([
            a_count as f64,
            odd(a_count),
            a_total,
            b_count as f64,
            odd(b_count),
            b_total,
        ]);
    }
    out
}

fn column(names: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = names
        .iter()
        .position(|n| n == name)
        .unwrap_or_else(|| panic!("no output {name} in {names:?}"));
    rows.iter().map(|r| r[i]).collect()
}

#[test]
fn integer_and_boolean_ports_are_recorded_and_connected_by_value_reference() {
    let want = expected();
    for reverse in [false, true] {
        let dir = counter_dir(reverse);
        let (names, rows) = run_counters(dir.path());
        // every Integer, Boolean and Real output, in the order the model description lists them
        let listed = if reverse {
            ["total", "odd", "count"]
        } else {
            ["count", "odd", "total"]
        };
        let expected_names: Vec<String> = ["a", "b"]
            .iter()
            .flat_map(|c| listed.iter().map(move |v| format!("{c}.{v}")))
            .collect();
        assert_eq!(names, expected_names, "reverse = {reverse}");
        for (k, name) in ["a.count", "a.odd", "a.total", "b.count", "b.odd", "b.total"]
            .iter()
            .enumerate()
        {
            let got = column(&names, &rows, name);
            let exact: Vec<f64> = want.iter().map(|w| w[k]).collect();
            assert_eq!(got, exact, "{name}, reverse = {reverse}");
        }
    }
}

#[test]
fn a_run_of_a_system_without_the_body_needs_no_gait_data_and_records_every_type() {
    let dir = counter_dir(true);
    let ssd = dir.path().join("counters.ssd");
    std::fs::write(&ssd, SSD).unwrap();
    // values set by name on the reversed FMU land on their own variables
    let sc = Scenario::parse(
        "name = 'counters'\nduration = 1.5\nstep = 0.125\n[set]\n'a.start_count' = 3\n'a.level' = 2.0\n'b.scale' = 0.5",
        dir.path(),
    )
    .unwrap();
    let out = dir.path().join("run");
    let opts = RunOptions {
        // a reference that does not exist: a system without a body must not read it
        setup: Setup::given(&ssd, dir.path(), &dir.path().join("no-such-reference.csv")),
        out: out.clone(),
        force: false,
        scheme: None,
        initial_inputs: InitialInputs::FromOutputs,
        stop: None,
        signals: Default::default(),
    };
    let summary = run(&sc, &opts, |_, _| ()).unwrap();
    assert!(summary.completed, "{:?}", summary.error);
    assert!(summary.metrics.is_none() && summary.body_weight.is_none());
    let s = Signals::read_run(&out).unwrap();
    let want = expected();
    assert_eq!(s.time.len(), STEPS + 1);
    for (k, name) in ["a.count", "a.odd", "a.total", "b.count", "b.odd", "b.total"]
        .iter()
        .enumerate()
    {
        let got = s.get(name).unwrap_or_else(|| panic!("signals.csv has no {name}"));
        let exact: Vec<f64> = want.iter().map(|w| w[k]).collect();
        assert_eq!(got, &exact[..], "{name}");
    }
    // and its plots are none rather than an error
    let plots = orchestrator::plots::plot_run(&out, None, &[]).unwrap();
    assert!(plots.is_empty(), "{plots:?}");
}

#[test]
fn a_connection_between_types_is_refused_with_both_ends_named() {
    let ssd = SSD.replace(
        r#"startConnector="count" endElement="b" endConnector="increment""#,
        r#"startConnector="count" endElement="b" endConnector="level""#,
    );
    let ssd = ssd.replace(
        r#"<ssd:Connection startElement="a" startConnector="total" endElement="b" endConnector="level"/>"#,
        "",
    );
    let dir = counter_dir(false);
    let e = match System::load(&SystemStructure::parse(&ssd).unwrap(), dir.path()) {
        Ok(_) => panic!("loaded"),
        Err(e) => e,
    };
    assert!(e.contains("types differ: a.count is Integer, b.level is Real"), "{e}");
}

#[test]
fn an_fmu_of_an_unknown_fmi_version_is_named_as_such() {
    let dir = counter_dir(false);
    let fmu = dir.path().join("counter4.fmu");
    rewrite_fmu(&dir.path().join("counter.fmu"), &fmu, |xml| {
        xml.replace("fmiVersion=\"2.0\"", "fmiVersion=\"4.0\"")
    });
    let e = orchestrator::fmu::Fmu::load(&fmu)
        .err()
        .expect("an FMI 4.0 FMU is refused")
        .to_string();
    assert!(
        e.contains("counter4.fmu") && e.contains("fmiVersion \"4.0\"") && e.contains("FMI 2.0 and FMI 3.0"),
        "{e}"
    );
}

/// The coupled system with the controller as FMI 3.0 (`cpg3.fmu`) runs exactly as with
/// `cpg.fmu`: the same library behind the other standard's calls.
#[test]
fn the_fmi3_controller_in_the_master_equals_the_fmi2_one() {
    let root = root();
    let ssd2 = std::fs::read_to_string(root.join("system/SystemStructure.ssd")).unwrap();
    let ssd3 = ssd2.replace("source=\"resources/cpg.fmu\"", "source=\"resources/cpg3.fmu\"");
    assert_ne!(ssd2, ssd3);
    let run = |ssd: &str| {
        let system = System::load(&SystemStructure::parse(ssd).unwrap(), &fmu_dir()).unwrap();
        let config = MasterConfig {
            start: 0.0,
            step: 1e-3,
            stop: None,
            scheme: Scheme::GaussSeidel,
            initial_inputs: InitialInputs::FromOutputs,
        };
        let mut m = Master::new(system, &[], &[], config).unwrap();
        let mut rows = Vec::new();
        for k in 0..1000 {
            m.step().unwrap();
            if k == 500 {
                // a rollback through the FMI 3.0 state functions lands on the same trajectory
                let saved = m.save().unwrap();
                m.step().unwrap();
                m.restore(&saved).unwrap();
            }
            rows.push((0..2).flat_map(|c| m.outputs(c).to_vec()).collect::<Vec<f64>>());
        }
        ((0..2).flat_map(|c| m.output_names(c)).collect::<Vec<_>>(), rows)
    };
    let (names2, rows2) = run(&ssd2);
    let (names3, rows3) = run(&ssd3);
    assert_eq!(names2, names3);
    let worst = rows2
        .iter()
        .zip(&rows3)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0f64, f64::max);
    assert!(worst <= 1e-12, "{worst}");
}
