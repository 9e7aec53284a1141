//! A scenario run: system + scenario → master → one output folder with every signal as CSV
//! (written as the run goes, so a failed run keeps what it computed) and a JSON summary.

use crate::master::{InitialInputs, Master, MasterConfig, Setting};
use crate::scenario::{Scenario, Scheme};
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
    pub metrics: Metrics,
}

/// Where a scenario holds `cpg.mlr.theta` at 1 or more (its freezing command).
pub fn freeze_windows(scenario: &Scenario) -> Vec<(f64, f64)> {
    let end = scenario.start + scenario.duration;
    let mut out = Vec::new();
    for s in scenario.schedules.iter().filter(|s| s.variable == "cpg.mlr.theta") {
        let mut open: Option<f64> = None;
        let n = 2000;
        for k in 0..=n {
            let t = scenario.start + scenario.duration * k as f64 / n as f64;
            let on = s.value(t) >= 1.0;
            match (on, open) {
                (true, None) => open = Some(t),
                (false, Some(a)) => {
                    out.push((a, t));
                    open = None;
                }
                _ => {}
            }
        }
        if let Some(a) = open {
            out.push((a, end));
        }
    }
    out
}

/// First gait numbers, when the system has a body (the full metrics come with the objective).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Metrics {
    pub mean_forward_speed: Option<f64>,
    pub pelvis_height_min: Option<f64>,
    pub pelvis_height_max: Option<f64>,
    pub mean_harness_force: Option<f64>,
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

struct Recorder {
    file: std::io::BufWriter<std::fs::File>,
    /// per component, the columns of its outputs
    columns: usize,
    pelvis: Option<(usize, usize, usize)>,
    harness: Option<(usize, usize)>,
    first_x: Option<(f64, f64)>,
    last_x: Option<(f64, f64)>,
    window_start: f64,
    heights: (f64, f64),
    harness_sum: (f64, u64),
}

impl Recorder {
    fn new(path: &Path, m: &Master, window_start: f64) -> Result<Recorder, String> {
        let file = std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let mut file = std::io::BufWriter::new(file);
        let mut names = vec!["time".to_string()];
        for c in 0..m.system.components.len() {
            names.extend(m.output_names(c));
        }
        writeln!(file, "{}", names.join(",")).map_err(|e| e.to_string())?;
        let find = |name: &str| -> Option<(usize, usize)> {
            let c = m.system.component("body")?;
            let i = m.output_names(c).iter().position(|n| n == name)?;
            Some((c, i))
        };
        let pelvis = match (find("body.pelvis.tx"), find("body.pelvis.ty")) {
            (Some((c, x)), Some((_, y))) => Some((c, x, y)),
            _ => None,
        };
        Ok(Recorder {
            file,
            columns: names.len(),
            pelvis,
            harness: find("body.harness.force"),
            first_x: None,
            last_x: None,
            window_start,
            heights: (f64::INFINITY, f64::NEG_INFINITY),
            harness_sum: (0.0, 0),
        })
    }

    fn record(&mut self, m: &Master) -> Result<(), String> {
        let t = m.time();
        let mut line = String::with_capacity(self.columns * 12);
        line.push_str(&format!("{t}"));
        for c in 0..m.system.components.len() {
            for v in m.outputs(c) {
                line.push(',');
                line.push_str(&format!("{v}"));
            }
        }
        writeln!(self.file, "{line}").map_err(|e| format!("writing the signals: {e}"))?;
        if let Some((c, x, y)) = self.pelvis {
            let (px, py) = (m.outputs(c)[x], m.outputs(c)[y]);
            if t >= self.window_start - 1e-12 {
                self.first_x.get_or_insert((t, px));
                self.last_x = Some((t, px));
            }
            self.heights = (self.heights.0.min(py), self.heights.1.max(py));
        }
        if let Some((c, i)) = self.harness {
            self.harness_sum.0 += m.outputs(c)[i];
            self.harness_sum.1 += 1;
        }
        Ok(())
    }

    fn metrics(&self) -> Metrics {
        let speed = match (self.first_x, self.last_x) {
            (Some((t0, x0)), Some((t1, x1))) if t1 > t0 => Some((x1 - x0) / (t1 - t0)),
            _ => None,
        };
        Metrics {
            mean_forward_speed: speed,
            pelvis_height_min: self.pelvis.map(|_| self.heights.0),
            pelvis_height_max: self.pelvis.map(|_| self.heights.1),
            mean_harness_force: (self.harness_sum.1 > 0).then(|| self.harness_sum.0 / self.harness_sum.1 as f64),
        }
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
    let signals = opts.out.join("signals.csv");
    let window = scenario.start + (2.0f64).min(scenario.duration / 3.0);
    let mut rec = Recorder::new(&signals, &master, window)?;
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
    rec.file.flush().map_err(|e| format!("writing the signals: {e}"))?;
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
        freeze_windows: freeze_windows(scenario),
        metrics: rec.metrics(),
    };
    let json = serde_json::to_string_pretty(&summary).expect("summary serializes");
    std::fs::write(opts.out.join("summary.json"), json).map_err(|e| format!("writing the summary: {e}"))?;
    crate::motion::write_mot(&opts.out, &scenario.name)?;
    Ok(summary)
}
