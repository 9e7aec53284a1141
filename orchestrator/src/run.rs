//! A scenario run: system + scenario → master → one output folder with every signal as CSV
//! (written as the run goes, so a failed run keeps what it computed) and a JSON summary.

use crate::master::{InitialInputs, Master, MasterConfig, Setting};
use crate::metrics::{GaitMetrics, Reference};
use crate::scenario::{Scenario, Scheme};
use crate::signals::Signals;
use crate::ssd::SystemStructure;
use crate::ssv::ParameterSet;
use crate::system::System;
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Debug, Clone)]
pub struct RunOptions {
    pub system: PathBuf,
    pub fmu_dir: PathBuf,
    pub out: PathBuf,
    /// replace an existing output folder
    pub force: bool,
    pub scheme: Option<Scheme>,
    pub initial_inputs: InitialInputs,
    /// the human reference kinematics for the similarity score; the EMG timing norms
    /// (`emg_onoff_timing_normative.csv`) are read from the same folder
    pub reference: PathBuf,
    /// when set (by a signal handler), the run stops at the next step and says so
    pub stop: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
}

/// What a run reports in `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub system: String,
    pub scheme: String,
    pub start: f64,
    pub duration: f64,
    pub step: f64,
    pub completed: bool,
    pub error: Option<String>,
    /// stopped by a signal (Ctrl-C, SIGTERM) before its end
    pub interrupted: bool,
    pub simulated_until: f64,
    pub steps: u64,
    pub wall_seconds: f64,
    pub signals: String,
    /// the weight of the body (N: its FMU's `body.mass` × g₀) that loads are judged against;
    /// `None` for systems without a body
    pub body_weight: Option<f64>,
    /// windows where θMLR ≥ 1 (the freeze command), for the plots
    pub freeze_windows: Vec<(f64, f64)>,
    /// `None` for systems without a body
    pub metrics: Option<GaitMetrics>,
    /// for each freezing window
    pub freezing: Vec<crate::metrics::FreezeMetrics>,
}

/// The file in every folder `gait run` writes: the names of the files the run wrote, one per
/// line. `--force` replaces only a folder holding it, and only those files.
pub const RUN_MARKER: &str = ".gait-run";

/// The files a run writes before its plots.
const RUN_FILES: [&str; 3] = ["signals.csv", "summary.json", "coordinates.mot"];

/// Make the output folder. An existing empty folder is used as it is; any other existing folder
/// is an error unless `force`, and `force` replaces only a folder that a run wrote (it holds
/// [`RUN_MARKER`]): the files that run wrote are removed, anything else in it stays.
pub fn prepare_output(out: &Path, force: bool) -> Result<(), String> {
    let empty = |p: &Path| std::fs::read_dir(p).map(|mut d| d.next().is_none()).unwrap_or(false);
    if out.exists() && !(out.is_dir() && empty(out)) {
        if !force {
            return Err(format!(
                "output folder {} exists: choose another (--out) or replace it (--force)",
                out.display()
            ));
        }
        let marker = out.join(RUN_MARKER);
        let listed = std::fs::read_to_string(&marker).map_err(|_| {
            format!(
                "--force replaces only a folder that gait run wrote, and {} holds no {RUN_MARKER} marker: \
                 choose another --out, or remove it yourself",
                out.display()
            )
        })?;
        for name in listed.lines().filter(|n| is_plain_file_name(n)) {
            let file = out.join(name);
            if file.is_file() {
                std::fs::remove_file(&file).map_err(|e| format!("cannot replace {}: {e}", file.display()))?;
            }
        }
        std::fs::remove_file(&marker).map_err(|e| format!("cannot replace {}: {e}", marker.display()))?;
    }
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    note_written(out, &RUN_FILES.map(PathBuf::from))
}

/// A bare name of a file in the folder itself (no separator, not `.` or `..`): the marker can
/// never name anything outside its folder.
fn is_plain_file_name(name: &str) -> bool {
    let p = Path::new(name);
    !name.is_empty() && p.file_name().is_some_and(|f| f == p.as_os_str()) && name != RUN_MARKER
}

/// Add files (paths in `out`, or bare names) to the run folder's marker, so that a later
/// `--force` replaces them too.
pub fn note_written(out: &Path, files: &[PathBuf]) -> Result<(), String> {
    let marker = out.join(RUN_MARKER);
    let mut names: Vec<String> = std::fs::read_to_string(&marker)
        .unwrap_or_default()
        .lines()
        .map(String::from)
        .collect();
    for f in files {
        if let Some(name) = f.file_name().and_then(|n| n.to_str()) {
            if is_plain_file_name(name) && !names.iter().any(|n| n == name) {
                names.push(name.to_string());
            }
        }
    }
    std::fs::write(&marker, names.join("\n") + "\n").map_err(|e| format!("cannot write {}: {e}", marker.display()))
}

/// The settings a scenario asks for: its parameter sets, then its single values, each checked
/// against its variable: settable before initialization (a parameter or an input), its FMI type
/// and its unit ([`crate::values`]).
pub fn settings(system: &System, scenario: &Scenario) -> Result<Vec<Setting>, String> {
    let mut out = Vec::new();
    for (comp, file) in &scenario.parameters {
        let c = system
            .component(comp)
            .ok_or_else(|| format!("parameters for {comp:?}: the system has no such component"))?;
        let set = ParameterSet::read(file)?;
        let what = format!("parameter set {}", file.display());
        for ((name, _), (written, unit)) in set.values.iter().zip(&set.written) {
            let v = system.components[c]
                .fmu
                .variable(name)
                .map_err(|e| format!("{what}: {e}"))?;
            settable(&what, v)?;
            let value = crate::values::for_variable(&what, *written, unit.as_deref(), v)?;
            out.push((c, name.clone(), value));
        }
    }
    for (path, written) in &scenario.set {
        let (c, vr) = system.resolve(path)?;
        let v = system.components[c].fmu.description().variables()[vr as usize].clone();
        let what = format!("set {path}");
        settable(&what, &v)?;
        out.push((
            c,
            v.name.clone(),
            crate::values::for_variable(&what, *written, None, &v)?,
        ));
    }
    Ok(out)
}

/// Only parameters and inputs can be given a value before a run (FMI 2.0: an output or a local
/// is computed by the FMU; a constant never changes).
fn settable(what: &str, v: &fmi2_model_description::ScalarVariable) -> Result<(), String> {
    use fmi2_model_description::Causality;
    match v.causality {
        Causality::Parameter | Causality::Input => Ok(()),
        other => Err(format!(
            "{what}: {} is {other:?}, not a parameter or an input: it cannot be set",
            v.name
        )),
    }
}

/// Streams every output of every component to CSV, one row per communication point, and keeps
/// the same values in memory for the run's metrics (the file need not be parsed back). Floats
/// are written with `ryu` (shortest round-trip form, as `Display` but ≈ 3× faster: formatting was
/// a quarter of a run's time); parsing the file gives the recorded values bit for bit.
struct Recorder {
    file: std::io::BufWriter<std::fs::File>,
    line: String,
    number: ryu::Buffer,
    names: Vec<String>,
    time: Vec<f64>,
    columns: Vec<Vec<f64>>,
    body_weight: Option<f64>,
}

impl Recorder {
    fn new(path: &Path, m: &mut Master) -> Result<Recorder, String> {
        let file = std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let mut file = std::io::BufWriter::new(file);
        let mut names = Vec::new();
        for c in 0..m.system.components.len() {
            names.extend(m.output_names(c));
        }
        writeln!(file, "time,{}", names.join(",")).map_err(|e| e.to_string())?;
        Ok(Recorder {
            file,
            line: String::new(),
            number: ryu::Buffer::new(),
            columns: vec![Vec::new(); names.len()],
            names,
            time: Vec::new(),
            body_weight: m.body_weight(),
        })
    }

    fn record(&mut self, m: &Master) -> Result<(), String> {
        self.line.clear();
        let t = m.time();
        self.line.push_str(self.number.format(t));
        self.time.push(t);
        let mut k = 0;
        for c in 0..m.system.components.len() {
            for &v in m.outputs(c) {
                self.line.push(',');
                self.line.push_str(self.number.format(v));
                self.columns[k].push(v);
                k += 1;
            }
        }
        self.line.push('\n');
        self.file
            .write_all(self.line.as_bytes())
            .map_err(|e| format!("writing the signals: {e}"))
    }

    fn flush(&mut self) -> Result<(), String> {
        self.file.flush().map_err(|e| format!("writing the signals: {e}"))
    }

    /// Flush the file and hand over the recorded signals.
    fn finish(mut self) -> Result<Signals, String> {
        self.file.flush().map_err(|e| format!("writing the signals: {e}"))?;
        Ok(
            Signals::from_columns(self.time, self.names.into_iter().zip(self.columns).collect())
                .with_body_weight(self.body_weight),
        )
    }
}

/// Run a scenario; `progress(step, steps)` is called after every step. Everything is set up
/// and checked (system, settings, FMU initialization, reference data) before the output folder
/// is made, so a refused set-up leaves nothing behind. The summary is also written when the run
/// fails or is interrupted (with `completed: false` and why); while it runs, `summary.json` says
/// how far it got, so even a killed run leaves a readable folder.
pub fn run(scenario: &Scenario, opts: &RunOptions, mut progress: impl FnMut(u64, u64)) -> Result<Summary, String> {
    let ssd = SystemStructure::read(&opts.system)?;
    let system = System::load(&ssd, &opts.fmu_dir)?;
    let settings = settings(&system, scenario)?;
    let scheme = opts.scheme.unwrap_or(scenario.scheme);
    let config = MasterConfig {
        start: scenario.start,
        step: scenario.step,
        stop: Some(scenario.start + scenario.duration),
        scheme,
        initial_inputs: opts.initial_inputs,
    };
    let reference = Reference::read(&opts.reference)?;
    let emg_norms = crate::metrics::read_emg_norms(&opts.reference.with_file_name("emg_onoff_timing_normative.csv"))?;
    let wall = Instant::now();
    let mut master = Master::new(system, &settings, &scenario.schedules, config).map_err(|e| e.to_string())?;
    prepare_output(&opts.out, opts.force)?;
    let windows = scenario.freeze_windows();
    let mut summary = Summary {
        scenario: scenario.name.clone(),
        system: opts.system.display().to_string(),
        scheme: format!("{scheme:?}"),
        start: scenario.start,
        duration: scenario.duration,
        step: scenario.step,
        completed: false,
        error: None,
        interrupted: false,
        simulated_until: master.time(),
        steps: 0,
        wall_seconds: 0.0,
        signals: "signals.csv".into(),
        body_weight: master.body_weight(),
        freeze_windows: windows.clone(),
        metrics: None,
        freezing: Vec::new(),
    };
    let provisional = |summary: &mut Summary, master: &Master| -> Result<(), String> {
        summary.simulated_until = master.time();
        summary.steps = master.steps_taken();
        summary.wall_seconds = wall.elapsed().as_secs_f64();
        summary.error = Some(format!(
            "did not finish: the run was still going at t = {} s (a killed process leaves this)",
            master.time()
        ));
        summary.write(&opts.out)
    };
    provisional(&mut summary, &master)?;
    let signals = opts.out.join("signals.csv");
    let mut rec = Recorder::new(&signals, &mut master)?;
    rec.record(&master)?;
    let steps = scenario.steps() as u64;
    // how far a killed run got: the summary is brought up to date once per simulated second
    let per_update = ((1.0 / scenario.step).round() as u64).max(1);
    let mut error = None;
    for k in 0..steps {
        if opts
            .stop
            .as_ref()
            .is_some_and(|s| s.load(std::sync::atomic::Ordering::Relaxed))
        {
            error = Some(format!("interrupted at t = {} s", master.time()));
            summary.interrupted = true;
            break;
        }
        if let Err(e) = master.step() {
            error = Some(e.to_string());
            break;
        }
        rec.record(&master)?;
        progress(k + 1, steps);
        if (k + 1) % per_update == 0 && k + 1 < steps {
            rec.flush()?;
            provisional(&mut summary, &master)?;
        }
    }
    let recorded = rec.finish()?;
    let window = scenario.scoring_window_start();
    let metrics = crate::metrics::metrics(&recorded, &reference, &emg_norms, window, &windows);
    // the gait metrics hold them already; a run without the body's signals has none of those
    let freezing = match &metrics {
        Some(m) => m.freezes.clone(),
        None => windows
            .iter()
            .filter_map(|w| crate::metrics::freeze_metrics(&recorded, *w))
            .collect(),
    };
    summary.completed = error.is_none();
    summary.error = error;
    summary.simulated_until = master.time();
    summary.steps = master.steps_taken();
    summary.wall_seconds = wall.elapsed().as_secs_f64();
    summary.metrics = metrics;
    summary.freezing = freezing;
    summary.write(&opts.out)?;
    crate::motion::write_mot(&opts.out, &recorded, &scenario.name)?;
    Ok(summary)
}

impl Summary {
    /// `summary.json` in `out`, replaced atomically.
    pub fn write(&self, out: &Path) -> Result<(), String> {
        let json = serde_json::to_string_pretty(self).expect("summary serializes");
        crate::optimize::write_atomically(&out.join("summary.json"), json.as_bytes())
            .map_err(|e| format!("writing the summary: {e}"))
    }
}
