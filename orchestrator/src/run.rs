//! A scenario run: system + scenario → master → one output folder with every signal as CSV
//! (written as the run goes, so a failed run keeps what it computed) and a JSON summary.

use crate::master::{InitialInputs, Master, MasterConfig, Setting};
use crate::metrics::{GaitMetrics, Reference};
use crate::plots::Signals;
use crate::scenario::{Scenario, ScheduleKind, Scheme};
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
    pub simulated_until: f64,
    pub steps: u64,
    pub wall_seconds: f64,
    pub signals: String,
    /// windows where θMLR ≥ 1 (the freeze command), for the plots
    pub freeze_windows: Vec<(f64, f64)>,
    /// `None` for systems without a body
    pub metrics: Option<GaitMetrics>,
    /// for each freezing window
    pub freezing: Vec<crate::metrics::FreezeMetrics>,
}

/// Where a scenario's gait metrics start: 2 s in (the start transient excluded), or a third of
/// a shorter run.
pub fn scoring_window_start(scenario: &Scenario) -> f64 {
    scenario.start + (2.0f64).min(scenario.duration / 3.0)
}

/// Where a scenario holds `cpg.mlr.theta` at 1 or more (its freezing command), exactly: the
/// value can only cross 1 at a schedule point or, when linear, inside a segment.
pub fn freeze_windows(scenario: &Scenario) -> Vec<(f64, f64)> {
    let (start, end) = (scenario.start, scenario.start + scenario.duration);
    let mut out = Vec::new();
    for s in scenario.schedules.iter().filter(|s| s.variable == "cpg.mlr.theta") {
        let mut cuts = vec![start, end];
        for (i, &(t, v)) in s.points.iter().enumerate() {
            cuts.push(t);
            if let (ScheduleKind::PiecewiseLinear, Some(&(t1, v1))) = (s.kind, s.points.get(i + 1)) {
                if (v - 1.0) * (v1 - 1.0) < 0.0 {
                    cuts.push(t + (1.0 - v) * (t1 - t) / (v1 - v));
                }
            }
        }
        cuts.retain(|t| (start..=end).contains(t));
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        for w in cuts.windows(2) {
            let on = s.value(0.5 * (w[0] + w[1])) >= 1.0;
            match out.last_mut() {
                Some((_, b)) if on && *b == w[0] => *b = w[1],
                _ if on => out.push((w[0], w[1])),
                _ => {}
            }
        }
    }
    out
}

/// Make the output folder; an existing one is an error unless `force`.
pub fn prepare_output(out: &Path, force: bool) -> Result<(), String> {
    if out.exists() {
        if !force {
            return Err(format!(
                "output folder {} exists: choose another (--out) or replace it (--force)",
                out.display()
            ));
        }
        std::fs::remove_dir_all(out).map_err(|e| format!("cannot replace {}: {e}", out.display()))?;
    }
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))
}

/// The settings a scenario asks for: its parameter sets, then its single values.
pub fn settings(system: &System, scenario: &Scenario) -> Result<Vec<Setting>, String> {
    let mut out = Vec::new();
    for (comp, file) in &scenario.parameters {
        let c = system
            .component(comp)
            .ok_or_else(|| format!("parameters for {comp:?}: the system has no such component"))?;
        let set = ParameterSet::read(file)?;
        for (name, value) in set.values {
            system.components[c]
                .fmu
                .variable(&name)
                .map_err(|e| format!("parameter set {}: {e}", file.display()))?;
            out.push((c, name, value));
        }
    }
    for (path, value) in &scenario.set {
        let (c, vr) = system.resolve(path)?;
        let name = system.components[c].fmu.description().variables()[vr as usize]
            .name
            .clone();
        out.push((c, name, *value));
    }
    Ok(out)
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
}

impl Recorder {
    fn new(path: &Path, m: &Master) -> Result<Recorder, String> {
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

    /// Flush the file and hand over the recorded signals.
    fn finish(mut self) -> Result<Signals, String> {
        self.file.flush().map_err(|e| format!("writing the signals: {e}"))?;
        Ok(Signals::from_columns(
            self.time,
            self.names.into_iter().zip(self.columns).collect(),
        ))
    }
}

/// Run a scenario; `progress(step, steps)` is called after every step. The summary is also
/// written when the run fails (with `completed: false` and the error).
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
    prepare_output(&opts.out, opts.force)?;
    let wall = Instant::now();
    let mut master = Master::new(system, &settings, &scenario.schedules, config).map_err(|e| e.to_string())?;
    let reference = Reference::read(&opts.reference)?;
    let emg_norms = crate::metrics::read_emg_norms(&opts.reference.with_file_name("emg_onoff_timing_normative.csv"))?;
    let signals = opts.out.join("signals.csv");
    let mut rec = Recorder::new(&signals, &master)?;
    rec.record(&master)?;
    let steps = scenario.steps() as u64;
    let mut error = None;
    for k in 0..steps {
        if let Err(e) = master.step() {
            error = Some(e.to_string());
            break;
        }
        rec.record(&master)?;
        progress(k + 1, steps);
    }
    let recorded = rec.finish()?;
    let window = scoring_window_start(scenario);
    let windows = freeze_windows(scenario);
    let metrics = crate::metrics::metrics(&recorded, &reference, &emg_norms, window, &windows);
    // the gait metrics hold them already; a run without the body's signals has none of those
    let freezing = match &metrics {
        Some(m) => m.freezes.clone(),
        None => windows
            .iter()
            .filter_map(|w| crate::metrics::freeze_metrics(&recorded, *w))
            .collect(),
    };
    let summary = Summary {
        scenario: scenario.name.clone(),
        system: opts.system.display().to_string(),
        scheme: format!("{scheme:?}"),
        start: scenario.start,
        duration: scenario.duration,
        step: scenario.step,
        completed: error.is_none(),
        error,
        simulated_until: master.time(),
        steps: master.steps_taken(),
        wall_seconds: wall.elapsed().as_secs_f64(),
        signals: "signals.csv".into(),
        freeze_windows: windows,
        metrics,
        freezing,
    };
    let json = serde_json::to_string_pretty(&summary).expect("summary serializes");
    std::fs::write(opts.out.join("summary.json"), json).map_err(|e| format!("writing the summary: {e}"))?;
    crate::motion::write_mot(&opts.out, &recorded, &scenario.name)?;
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn freeze_windows_are_exact() {
        let sc = |kind: &str, pts: &str| {
            Scenario::parse(
                &format!("name = 'f'\nduration = 12.0\n[[schedule]]\nvariable = 'cpg.mlr.theta'\nkind = '{kind}'\npoints = {pts}"),
                Path::new("."),
            )
            .unwrap()
        };
        assert_eq!(
            freeze_windows(&sc("piecewise-constant", "[[0.0, 0.0], [3.0, 5.0], [7.0, 0.0]]")),
            vec![(3.0, 7.0)]
        );
        assert_eq!(
            freeze_windows(&sc(
                "piecewise-linear",
                "[[2.0, 0.0], [4.0, 2.0], [8.0, 2.0], [10.0, 0.0]]"
            )),
            vec![(3.0, 9.0)]
        );
    }
}
