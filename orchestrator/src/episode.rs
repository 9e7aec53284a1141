//! One episode, the single implementation of "run this scenario with these settings": the
//! master built on a system, stepped to the scenario's end (optionally one second past it,
//! unrecorded, where a fall still counts), every output kept in memory and streamed to a
//! [`Sink`], stopped at a fall when asked. `gait run` streams to CSV and keeps going after a
//! fall; `gait optimize` keeps the rows in memory and stops at the fall.

use crate::events::FallWatch;
use crate::master::{InitialInputs, Master, MasterConfig, Setting};
use crate::scenario::{Scenario, Scheme};
use crate::signals::Signals;
use crate::ssv::ParameterSet;
use crate::system::System;
use std::sync::atomic::{AtomicBool, Ordering};

/// How the episode runs besides its scenario and settings.
#[derive(Debug, Clone, Copy)]
pub struct EpisodeOptions {
    /// the scenario's coupling scheme unless given
    pub scheme: Option<Scheme>,
    pub initial_inputs: InitialInputs,
    /// run one second (in whole steps) past the scenario's end: not recorded, but a fall there
    /// counts (a search must not pay for a gait that ends in a fall just after the window)
    pub overtime: bool,
    /// end the episode at the first fall (see [`FallWatch`])
    pub stop_at_fall: bool,
}

/// Where an episode's rows go as they are made, besides the in-memory signals.
pub trait Sink {
    /// A row of every component's outputs at the master's time (the order of
    /// [`Master::output_names`]), the first at the start.
    fn row(&mut self, master: &Master) -> Result<(), String>;

    /// After step `k` of `steps` (1-based): progress, or bringing a file up to date.
    fn stepped(&mut self, _master: &Master, _k: u64, _steps: u64) -> Result<(), String> {
        Ok(())
    }
}

/// A sink that keeps nothing beyond the in-memory signals.
pub struct NoSink;

impl Sink for NoSink {
    fn row(&mut self, _: &Master) -> Result<(), String> {
        Ok(())
    }
}

/// How an episode ended.
#[derive(Debug, Clone, PartialEq)]
pub enum End {
    /// it ran to its last step
    Completed,
    /// it stopped at a fall ([`EpisodeOptions::stop_at_fall`])
    Fell,
    /// a step failed (the FMU's message)
    Failed(String),
    /// the stop flag was raised (Ctrl-C, SIGTERM)
    Interrupted,
}

/// What an episode gives back.
pub struct Outcome {
    /// every output over the scenario's own duration (not the overtime)
    pub signals: Signals,
    pub end: End,
    /// when the body first fell, overtime included (watched only when the episode stops at a
    /// fall or runs overtime)
    pub fell_at: Option<f64>,
    /// the master's time at the end
    pub until: f64,
    /// the simulated time since the scenario's start
    pub simulated: f64,
    pub steps: u64,
    /// the duration the episode was to run: the scenario's, plus any overtime
    pub duration: f64,
    /// the system, for the next episode
    pub system: System,
}

/// An episode set up and checked (the FMUs instantiated, set and initialized), not yet run.
pub struct Episode<'a> {
    scenario: &'a Scenario,
    master: Master,
    options: EpisodeOptions,
    extra_steps: usize,
    /// the scenario's duration with the overtime
    duration: f64,
    body_weight: Option<f64>,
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
        let (c, v) = system.resolve(path)?;
        let what = format!("set {path}");
        settable(&what, v)?;
        out.push((
            c,
            v.name.clone(),
            crate::values::for_variable(&what, *written, None, v)?,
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

/// The body's outputs a fall is judged on, and its weight.
struct BodyWatch {
    component: usize,
    height: usize,
    harness: usize,
    watch: FallWatch,
}

impl<'a> Episode<'a> {
    /// Build the master on `system` with `settings` (applied in order) and the scenario's
    /// schedules.
    pub fn new(
        system: System,
        scenario: &'a Scenario,
        settings: &[Setting],
        options: EpisodeOptions,
    ) -> Result<Episode<'a>, String> {
        // one second more, in whole steps: the last step must end on the grid, not past the stop
        let extra_steps = if options.overtime {
            (1.0 / scenario.step - 1e-9).ceil() as usize
        } else {
            0
        };
        let duration = scenario.duration + extra_steps as f64 * scenario.step;
        let config = MasterConfig {
            start: scenario.start,
            step: scenario.step,
            stop: Some(scenario.start + duration),
            scheme: options.scheme.unwrap_or(scenario.scheme),
            initial_inputs: options.initial_inputs.or_zero(scenario.initial_inputs),
        };
        let mut master = Master::new(system, settings, &scenario.schedules, config).map_err(|e| e.to_string())?;
        let body_weight = master.body_weight();
        Ok(Episode {
            scenario,
            master,
            options,
            extra_steps,
            duration,
            body_weight,
        })
    }

    /// The weight of the body (N), when the system has one that says its mass.
    pub fn body_weight(&self) -> Option<f64> {
        self.body_weight
    }

    /// The master, before the run.
    pub fn master(&self) -> &Master {
        &self.master
    }

    /// The fall rule on the body's outputs, when the episode stops at a fall or runs past its
    /// end; an error when the system has no body to watch then.
    fn body_watch(&self) -> Result<Option<BodyWatch>, String> {
        // a run to the end judges its falls from the recorded signals: nothing to watch
        if !(self.options.stop_at_fall || self.options.overtime) {
            return Ok(None);
        }
        let m = &self.master;
        let body = m
            .system
            .component("body")
            .ok_or("the system has no component \"body\"")?;
        let names = m.output_names(body);
        let find = |n: &str| names.iter().position(|x| x == n);
        let (Some(height), Some(harness), Some(weight)) =
            (find("body.pelvis.ty"), find("body.harness.force"), self.body_weight)
        else {
            return Err("the body has no body.pelvis.ty, body.harness.force or body.mass to watch for a fall".into());
        };
        let watch = FallWatch::new(m.outputs(body)[height], &self.scenario.freeze_windows(), weight);
        Ok(Some(BodyWatch {
            component: body,
            height,
            harness,
            watch,
        }))
    }

    /// Step to the end (or the first fall, or a failed step, or the raised `stop` flag),
    /// recording every row in memory and in `sink`. A sink's error ends the run with it.
    pub fn run(self, sink: &mut dyn Sink, stop: Option<&AtomicBool>) -> Result<Outcome, String> {
        let mut fall = self.body_watch()?;
        let Episode {
            scenario,
            mut master,
            options,
            extra_steps,
            duration,
            body_weight,
        } = self;
        let names: Vec<String> = (0..master.system.components.len())
            .flat_map(|c| master.output_names(c))
            .collect();
        // every row of the scoring window, reserved at once: growing 444 columns by doubling
        // copied each of them a dozen times and held up to twice the memory
        let rows = scenario.steps() + 1;
        let mut columns: Vec<Vec<f64>> = (0..names.len()).map(|_| Vec::with_capacity(rows)).collect();
        let mut time = Vec::with_capacity(rows);
        let record = |m: &Master, columns: &mut Vec<Vec<f64>>, time: &mut Vec<f64>| {
            time.push(m.time());
            let mut k = 0;
            for c in 0..m.system.components.len() {
                for &v in m.outputs(c) {
                    columns[k].push(v);
                    k += 1;
                }
            }
        };
        record(&master, &mut columns, &mut time);
        sink.row(&master)?;
        let steps = (scenario.steps() + extra_steps) as u64;
        // the overtime is not recorded: it only checks that the gait does not end in a fall
        let recorded_until = scenario.start + scenario.duration + 1e-9;
        let (mut end, mut fell_at) = (End::Completed, None);
        for k in 0..steps {
            if stop.is_some_and(|s| s.load(Ordering::Relaxed)) {
                end = End::Interrupted;
                break;
            }
            if let Err(e) = master.step() {
                end = End::Failed(e.to_string());
                break;
            }
            if master.time() <= recorded_until {
                record(&master, &mut columns, &mut time);
                sink.row(&master)?;
            }
            if let Some(f) = &mut fall {
                let o = master.outputs(f.component);
                if f.watch.push(master.time(), o[f.height], o[f.harness]) {
                    fell_at.get_or_insert(master.time());
                    if options.stop_at_fall {
                        end = End::Fell;
                        break;
                    }
                }
            }
            sink.stepped(&master, k + 1, steps)?;
        }
        let signals =
            Signals::from_columns(time, names.into_iter().zip(columns).collect()).with_body_weight(body_weight);
        Ok(Outcome {
            signals,
            end,
            fell_at,
            until: master.time(),
            simulated: master.time() - scenario.start,
            steps: master.steps_taken(),
            duration,
            system: master.system,
        })
    }
}
