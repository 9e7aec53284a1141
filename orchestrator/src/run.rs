//! A scenario run: system + scenario → master → one output folder with every signal as CSV or
//! an Arrow IPC stream (written as the run goes, so a failed run keeps what it computed) and a
//! JSON summary.

use crate::episode::{settings, End, Episode, EpisodeOptions, Sink};
use crate::install::Setup;
use crate::master::{InitialInputs, Master};
use crate::metrics::GaitMetrics;
use crate::scenario::{Scenario, Scheme};
use crate::signal_writer::{SignalFormat, SignalWriter};
use crate::ssd::SystemStructure;
use crate::system::System;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Debug, Clone)]
pub struct RunOptions {
    /// the system, its FMUs and the human reference kinematics for the similarity score (the
    /// EMG timing norms and ground forces are read from the same folder; only for a system with
    /// a `body`)
    pub setup: Setup,
    pub out: PathBuf,
    /// replace an existing output folder
    pub force: bool,
    pub scheme: Option<Scheme>,
    pub initial_inputs: InitialInputs,
    /// when set (by a signal handler), the run stops at the next step and says so
    pub stop: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
    /// how the signals are written (`signals.csv` or `signals.arrows`)
    pub signals: SignalFormat,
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

/// The files a run writes before its plots, besides its signals.
const RUN_FILES: [&str; 2] = ["summary.json", "coordinates.mot"];

/// Make the output folder for a run that writes `signals` and [`RUN_FILES`]. An existing empty
/// folder is used as it is; any other existing folder is an error unless `force`, and `force`
/// replaces only a folder that a run wrote (it holds [`RUN_MARKER`]): the files that run wrote
/// are removed, anything else in it stays.
pub fn prepare_output(out: &Path, force: bool, signals: SignalFormat) -> Result<(), String> {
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
    let files: Vec<PathBuf> = std::iter::once(signals.file_name())
        .chain(RUN_FILES)
        .map(PathBuf::from)
        .collect();
    note_written(out, &files)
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

/// Streams every output of every component to the signals file ([`SignalWriter`], on its own thread), one row
/// per communication point (the episode keeps the same values in memory for the run's metrics,
/// so the file need not be parsed back), and keeps `summary.json` up to date once per simulated
/// second.
struct RecordingSink<'a, P: FnMut(u64, u64)> {
    writer: SignalWriter,
    summary: &'a mut Summary,
    out: &'a Path,
    wall: Instant,
    /// steps between updates of the summary
    per_update: u64,
    progress: P,
}

impl<'a, P: FnMut(u64, u64)> RecordingSink<'a, P> {
    fn new(
        format: SignalFormat,
        m: &Master,
        summary: &'a mut Summary,
        out: &'a Path,
        progress: P,
    ) -> Result<Self, String> {
        let names: Vec<String> = (0..m.system.components.len()).flat_map(|c| m.output_names(c)).collect();
        let step = summary.step;
        Ok(RecordingSink {
            writer: SignalWriter::create(&out.join(format.file_name()), &names, format)?,
            summary,
            out,
            wall: Instant::now(),
            per_update: ((1.0 / step).round() as u64).max(1),
            progress,
        })
    }

    fn flush(&mut self) -> Result<(), String> {
        self.writer.flush()
    }

    /// Every row in the file, the writer ended.
    fn finish(self) -> Result<(), String> {
        self.writer.finish()
    }

    /// How far the run got, in case it is killed: the summary says it did not finish.
    fn provisional(&mut self, master: &Master) -> Result<(), String> {
        self.summary.simulated_until = master.time();
        self.summary.steps = master.steps_taken();
        self.summary.wall_seconds = self.wall.elapsed().as_secs_f64();
        self.summary.error = Some(format!(
            "did not finish: the run was still going at t = {} s (a killed process leaves this)",
            master.time()
        ));
        self.summary.write_provisional(self.out)
    }
}

impl<P: FnMut(u64, u64)> Sink for RecordingSink<'_, P> {
    fn row(&mut self, m: &Master) -> Result<(), String> {
        let values = (0..m.system.components.len()).flat_map(|c| m.outputs(c).iter().copied());
        self.writer.row(m.time(), values)
    }

    fn stepped(&mut self, master: &Master, k: u64, steps: u64) -> Result<(), String> {
        (self.progress)(k, steps);
        // how far a killed run got: the summary is brought up to date once per simulated second
        if k.is_multiple_of(self.per_update) && k < steps {
            self.flush()?;
            self.provisional(master)?;
        }
        Ok(())
    }
}

/// Run a scenario; `progress(step, steps)` is called after every step. Everything is set up
/// and checked (system, settings, FMU initialization, reference data) before the output folder
/// is made, so a refused set-up leaves nothing behind. The summary is also written when the run
/// fails or is interrupted (with `completed: false` and why); while it runs, `summary.json` says
/// how far it got, so even a killed run leaves a readable folder.
pub fn run(scenario: &Scenario, opts: &RunOptions, progress: impl FnMut(u64, u64)) -> Result<Summary, String> {
    let system_file = opts.setup.system_file()?;
    let ssd = SystemStructure::read(&system_file)?;
    let system = System::load(&ssd, &opts.setup.fmus()?)?;
    let settings = settings(&system, scenario)?;
    let scheme = opts.scheme.unwrap_or(scenario.scheme);
    // the gait's measures need the human reference; any other system runs without it
    let (reference, emg_norms) = match system.component("body") {
        Some(_) => {
            let (reference, norms) = crate::metrics::read_reference_and_norms(&opts.setup.reference_file()?)?;
            (Some(reference), norms)
        }
        None => (None, Vec::new()),
    };
    let wall = Instant::now();
    let options = EpisodeOptions {
        scheme: Some(scheme),
        initial_inputs: opts.initial_inputs,
        overtime: false,
        stop_at_fall: false,
    };
    let episode = Episode::new(system, scenario, &settings, options)?;
    prepare_output(&opts.out, opts.force, opts.signals)?;
    let windows = scenario.freeze_windows();
    let mut summary = Summary {
        scenario: scenario.name.clone(),
        system: system_file.display().to_string(),
        scheme: format!("{scheme:?}"),
        start: scenario.start,
        duration: scenario.duration,
        step: scenario.step,
        completed: false,
        error: None,
        interrupted: false,
        simulated_until: episode.master().time(),
        steps: 0,
        wall_seconds: 0.0,
        signals: opts.signals.file_name().into(),
        body_weight: episode.body_weight(),
        freeze_windows: windows.clone(),
        metrics: None,
        freezing: Vec::new(),
    };
    let mut sink = RecordingSink::new(opts.signals, episode.master(), &mut summary, &opts.out, progress)?;
    sink.provisional(episode.master())?;
    let outcome = episode.run(&mut sink, opts.stop.as_deref())?;
    sink.finish()?;
    let recorded = &outcome.signals;
    let error = match &outcome.end {
        End::Completed | End::Fell => None,
        End::Failed(e) => Some(e.clone()),
        End::Interrupted => {
            summary.interrupted = true;
            Some(format!("interrupted at t = {} s", outcome.until))
        }
    };
    let metrics = reference
        .as_ref()
        .and_then(|r| crate::metrics::scenario_metrics(recorded, r, &emg_norms, scenario));
    // the gait metrics hold them already; a run without the body's signals has none of those
    let freezing = match &metrics {
        Some(m) => m.freezes.clone(),
        None => windows
            .iter()
            .filter_map(|w| crate::metrics::freeze_metrics(recorded, *w))
            .collect(),
    };
    summary.completed = error.is_none();
    summary.error = error;
    summary.simulated_until = outcome.until;
    summary.steps = outcome.steps;
    summary.wall_seconds = wall.elapsed().as_secs_f64();
    summary.metrics = metrics;
    summary.freezing = freezing;
    summary.write(&opts.out)?;
    crate::motion::write_mot(&opts.out, recorded, &scenario.name)?;
    Ok(summary)
}

impl Summary {
    /// `summary.json` in `out`, replaced atomically and synced to disk.
    pub fn write(&self, out: &Path) -> Result<(), String> {
        self.replace(out, crate::files::write_atomically)
    }

    /// As [`Summary::write`], unsynced: a running run's summary, which the next one supersedes.
    fn write_provisional(&self, out: &Path) -> Result<(), String> {
        self.replace(out, crate::files::write_atomically_unsynced)
    }

    fn replace(&self, out: &Path, write: fn(&Path, &[u8]) -> std::io::Result<()>) -> Result<(), String> {
        let json = serde_json::to_string_pretty(self).expect("summary serializes");
        write(&out.join("summary.json"), json.as_bytes()).map_err(|e| format!("writing the summary: {e}"))
    }
}
