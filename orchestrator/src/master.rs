//! The master algorithm: FMUs stepped together on the exact grid t_n = t0 + n·h, Gauss–Seidel
//! (in the SSD's component order: controller, then body) or Jacobi.
//!
//! FMI 2.0 allows no iteration at one time point (no Get after Set without a DoStep), and our
//! FMUs have no direct feedthrough, so each step is: set inputs → DoStep → read outputs.

use crate::fmu::{FmuError, Instance, SavedState};
use crate::scenario::{Schedule, Scheme};
use crate::system::System;
use fmi2_model_description::{BaseType, Causality};

/// A failure during a run: when, and the FMU's own words.
#[derive(Debug, Clone, PartialEq)]
pub struct RunError {
    pub time: f64,
    pub message: String,
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at t = {:.6} s: {}", self.time, self.message)
    }
}

impl std::error::Error for RunError {}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InitialInputs {
    /// connected inputs start from the other FMUs' initial outputs
    #[default]
    FromOutputs,
    /// connected inputs start at 0, as fmpy's `simulate_ssp` does
    Zero,
}

#[derive(Debug, Clone)]
pub struct MasterConfig {
    pub start: f64,
    pub step: f64,
    pub stop: Option<f64>,
    pub scheme: Scheme,
    pub initial_inputs: InitialInputs,
}

/// A parameter or start value to apply before initialization: (component, variable, value).
pub type Setting = (usize, String, f64);

/// Both FMUs' saved states and the master's own, for rollback.
#[derive(Debug, Clone, PartialEq)]
pub struct MasterState {
    n: u64,
    links: Vec<f64>,
    components: Vec<SavedState>,
}

pub struct Master {
    pub system: System,
    instances: Vec<Instance>,
    config: MasterConfig,
    /// steps taken: the time is config.start + n·step
    n: u64,
    /// per component: value references of its Real outputs, and their latest values
    output_vrs: Vec<Vec<u32>>,
    outputs: Vec<Vec<f64>>,
    /// per link: index of its source in `outputs[from]`
    link_source: Vec<usize>,
    /// latest value carried by each link
    links: Vec<f64>,
    /// per component: (link, input vr)
    inputs: Vec<Vec<(usize, u32)>>,
    schedules: Vec<(usize, u32, Schedule)>,
    scratch_vrs: Vec<u32>,
    scratch_values: Vec<f64>,
    /// wall time inside each component's FMI calls (set, step, get), for the benchmark
    fmu_seconds: Vec<f64>,
}

fn fmu_error(t: f64, e: FmuError) -> RunError {
    RunError {
        time: t,
        message: e.to_string(),
    }
}

impl Master {
    pub fn new(
        system: System,
        settings: &[Setting],
        schedules: &[Schedule],
        config: MasterConfig,
    ) -> Result<Master, RunError> {
        let t0 = config.start;
        let err = |m: String| RunError { time: t0, message: m };
        let mut resolved = Vec::new();
        for s in schedules {
            let (c, vr) = system.resolve(&s.variable).map_err(err)?;
            let v = &system.components[c].fmu.description().variables()[vr as usize];
            if v.causality != Causality::Input {
                return Err(err(format!(
                    "schedule of {}: not an input (causality {:?})",
                    s.variable, v.causality
                )));
            }
            if system.links.iter().any(|l| l.to == c && l.to_vr == vr) {
                return Err(err(format!(
                    "schedule of {}: the input is already connected",
                    s.variable
                )));
            }
            resolved.push((c, vr, s.clone()));
        }
        let mut instances = Vec::new();
        for (ci, comp) in system.components.iter().enumerate() {
            let mut inst = comp.fmu.instantiate(&comp.name).map_err(|e| fmu_error(t0, e))?;
            inst.setup_experiment(t0, config.stop).map_err(|e| fmu_error(t0, e))?;
            for (c, name, value) in settings.iter().filter(|s| s.0 == ci) {
                let _ = c;
                let v = comp.fmu.variable(name).map_err(|e| fmu_error(t0, e))?;
                let vr = [v.value_reference];
                let r = match v.base_type() {
                    Some(BaseType::Real) => inst.set_real(&vr, &[*value]),
                    Some(BaseType::Integer) => inst.set_integer(&vr, &[*value as i32]),
                    Some(BaseType::Boolean) => inst.set_boolean(&vr, &[*value != 0.0]),
                    _ => {
                        return Err(err(format!(
                            "{}.{name}: only Real, Integer and Boolean can be set",
                            comp.name
                        )))
                    }
                };
                r.map_err(|e| fmu_error(t0, e))?;
            }
            inst.enter_initialization_mode().map_err(|e| fmu_error(t0, e))?;
            inst.exit_initialization_mode().map_err(|e| fmu_error(t0, e))?;
            instances.push(inst);
        }
        let output_vrs: Vec<Vec<u32>> = system
            .components
            .iter()
            .map(|c| {
                c.fmu
                    .description()
                    .variables()
                    .iter()
                    .filter(|v| v.causality == Causality::Output && v.base_type() == Some(BaseType::Real))
                    .map(|v| v.value_reference)
                    .collect()
            })
            .collect();
        let link_source = system
            .links
            .iter()
            .map(|l| {
                output_vrs[l.from]
                    .iter()
                    .position(|&v| v == l.from_vr)
                    .expect("a link starts at a Real output")
            })
            .collect();
        let mut inputs = vec![Vec::new(); system.components.len()];
        for (i, l) in system.links.iter().enumerate() {
            inputs[l.to].push((i, l.to_vr));
        }
        let outputs = output_vrs.iter().map(|v| vec![0.0; v.len()]).collect();
        let n_links = system.links.len();
        let mut m = Master {
            system,
            instances,
            config,
            n: 0,
            output_vrs,
            outputs,
            link_source,
            links: vec![0.0; n_links],
            inputs,
            schedules: resolved,
            scratch_vrs: Vec::new(),
            scratch_values: Vec::new(),
            fmu_seconds: Vec::new(),
        };
        m.fmu_seconds = vec![0.0; m.instances.len()];
        for c in 0..m.instances.len() {
            m.read_outputs(c)?;
        }
        if m.config.initial_inputs == InitialInputs::FromOutputs {
            for i in 0..n_links {
                m.links[i] = m.outputs[m.system.links[i].from][m.link_source[i]];
            }
        }
        Ok(m)
    }

    /// Current time on the exact grid.
    pub fn time(&self) -> f64 {
        self.config.start + self.n as f64 * self.config.step
    }

    pub fn steps_taken(&self) -> u64 {
        self.n
    }

    /// Latest Real outputs of a component (order of [`Master::output_names`]).
    pub fn outputs(&self, c: usize) -> &[f64] {
        &self.outputs[c]
    }

    /// `component.variable` names of every component's Real outputs.
    pub fn output_names(&self, c: usize) -> Vec<String> {
        let comp = &self.system.components[c];
        self.output_vrs[c]
            .iter()
            .map(|&vr| format!("{}.{}", comp.name, comp.fmu.description().variables()[vr as usize].name))
            .collect()
    }

    /// The body's weight: its FMU's `body.mass` × standard gravity, when the system has a
    /// component `body` that says its mass (the metrics judge loads against it, so that they
    /// follow a scaled body).
    pub fn body_weight(&mut self) -> Option<f64> {
        let c = self.system.component("body")?;
        let vr = self.system.components[c]
            .fmu
            .description()
            .variable("body.mass")?
            .value_reference;
        let mut mass = [0.0];
        self.instances[c].get_real(&[vr], &mut mass).ok()?;
        Some(mass[0] * crate::signals::STANDARD_GRAVITY)
    }

    pub fn instance(&mut self, c: usize) -> &mut Instance {
        &mut self.instances[c]
    }

    fn read_outputs(&mut self, c: usize) -> Result<(), RunError> {
        let t = self.time();
        let (vrs, out) = (&self.output_vrs[c], &mut self.outputs[c]);
        self.instances[c].get_real(vrs, out).map_err(|e| fmu_error(t, e))
    }

    fn refresh_links_from(&mut self, c: usize) {
        for (i, l) in self.system.links.iter().enumerate() {
            if l.from == c {
                self.links[i] = self.outputs[c][self.link_source[i]];
            }
        }
    }

    fn set_inputs(&mut self, c: usize, t: f64) -> Result<(), RunError> {
        self.scratch_vrs.clear();
        self.scratch_values.clear();
        for &(link, vr) in &self.inputs[c] {
            self.scratch_vrs.push(vr);
            self.scratch_values.push(self.links[link]);
        }
        for (sc, vr, s) in &self.schedules {
            if *sc == c {
                self.scratch_vrs.push(*vr);
                self.scratch_values.push(s.value(t));
            }
        }
        if self.scratch_vrs.is_empty() {
            return Ok(());
        }
        self.instances[c]
            .set_real(&self.scratch_vrs, &self.scratch_values)
            .map_err(|e| fmu_error(t, e))
    }

    /// One communication step from t_n to t_{n+1}.
    pub fn step(&mut self) -> Result<(), RunError> {
        let t = self.time();
        let h = self.config.step;
        let n = self.instances.len();
        let clock = std::time::Instant::now;
        match self.config.scheme {
            Scheme::GaussSeidel => {
                for c in 0..n {
                    let start = clock();
                    self.set_inputs(c, t)?;
                    self.instances[c].do_step(t, h).map_err(|e| fmu_error(t, e))?;
                    self.read_outputs(c)?;
                    self.fmu_seconds[c] += start.elapsed().as_secs_f64();
                    self.refresh_links_from(c);
                }
            }
            Scheme::Jacobi => {
                for c in 0..n {
                    let start = clock();
                    self.set_inputs(c, t)?;
                    self.fmu_seconds[c] += start.elapsed().as_secs_f64();
                }
                for c in 0..n {
                    let start = clock();
                    self.instances[c].do_step(t, h).map_err(|e| fmu_error(t, e))?;
                    self.fmu_seconds[c] += start.elapsed().as_secs_f64();
                }
                for c in 0..n {
                    let start = clock();
                    self.read_outputs(c)?;
                    self.fmu_seconds[c] += start.elapsed().as_secs_f64();
                    self.refresh_links_from(c);
                }
            }
        }
        self.n += 1;
        Ok(())
    }

    /// Wall time spent inside each component's FMI calls (inputs, step, outputs) so far.
    pub fn fmu_seconds(&self) -> &[f64] {
        &self.fmu_seconds
    }

    /// Save every FMU's state and the master's, for rollback.
    pub fn save(&mut self) -> Result<MasterState, RunError> {
        let t = self.time();
        let components = self
            .instances
            .iter_mut()
            .map(|i| i.save_state().map_err(|e| fmu_error(t, e)))
            .collect::<Result<_, _>>()?;
        Ok(MasterState {
            n: self.n,
            links: self.links.clone(),
            components,
        })
    }

    /// Go back to a saved point.
    pub fn restore(&mut self, s: &MasterState) -> Result<(), RunError> {
        let t = self.config.start + s.n as f64 * self.config.step;
        for (i, st) in self.instances.iter_mut().zip(&s.components) {
            i.restore_state(st).map_err(|e| fmu_error(t, e))?;
        }
        self.n = s.n;
        self.links = s.links.clone();
        for c in 0..self.instances.len() {
            self.read_outputs(c)?;
        }
        Ok(())
    }
}
