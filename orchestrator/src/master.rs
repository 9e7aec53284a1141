//! The master algorithm: FMUs stepped together on the exact grid t_n = t0 + n·h, Gauss–Seidel
//! (in the SSD's component order: controller, then body) or Jacobi.
//!
//! FMI 2.0 allows no iteration at one time point (no Get after Set without a DoStep), and our
//! FMUs have no direct feedthrough, so each step is: set inputs → DoStep → read outputs.
//!
//! Every Real, Integer, Boolean and Enumeration output is recorded and can be connected
//! ([`Port`]); values travel as f64 (exact for 32-bit integers). Variables are addressed by value
//! reference, never by position.

use crate::fmu::{FmuError, Instance, SavedState};
use crate::scenario::{Schedule, Scheme};
use crate::system::{Port, System};
use fmi2_model_description::Causality;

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

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum InitialInputs {
    /// connected inputs start from the other FMUs' initial outputs
    #[default]
    FromOutputs,
    /// connected inputs start at 0, as fmpy's `simulate_ssp` does
    Zero,
}

impl InitialInputs {
    /// Zero if either asks for it (a run option or the scenario), else from the outputs.
    pub fn or_zero(self, other: InitialInputs) -> InitialInputs {
        if self == InitialInputs::Zero || other == InitialInputs::Zero {
            InitialInputs::Zero
        } else {
            InitialInputs::FromOutputs
        }
    }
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

/// The value references of one type's variables, and where each value goes (or comes from) in
/// a component's list of values.
#[derive(Debug, Clone, Default)]
struct Typed {
    vrs: Vec<u32>,
    positions: Vec<usize>,
}

impl Typed {
    fn push(&mut self, vr: u32, position: usize) {
        self.vrs.push(vr);
        self.positions.push(position);
    }

    /// The runs of consecutive positions, as (index, position, length): the values read go to
    /// their places one slice per run (an FMU's outputs are a few such runs).
    fn position_runs(&self) -> Vec<(usize, usize, usize)> {
        let mut runs: Vec<(usize, usize, usize)> = Vec::new();
        for (i, &p) in self.positions.iter().enumerate() {
            match runs.last_mut() {
                Some((_, at, len)) if *at + *len == p => *len += 1,
                _ => runs.push((i, p, 1)),
            }
        }
        runs
    }
}

/// Variables of one component grouped by how FMI 2.0 reads and writes them.
#[derive(Debug, Clone, Default)]
struct ByType {
    real: Typed,
    integer: Typed,
    boolean: Typed,
}

impl ByType {
    fn typed(&mut self, port: Port) -> &mut Typed {
        match port {
            Port::Real => &mut self.real,
            Port::Integer => &mut self.integer,
            Port::Boolean => &mut self.boolean,
        }
    }
}

/// One component's recorded outputs: every output a [`Port`] can carry, in the order of its
/// model description.
#[derive(Debug, Clone)]
struct Outputs {
    names: Vec<String>,
    vrs: Vec<u32>,
    reads: ByType,
    /// [`Typed::position_runs`] of the Reals (one from 0 to 0: read straight into place)
    real_runs: Vec<(usize, usize, usize)>,
}

impl Outputs {
    fn of(component: &crate::system::LoadedComponent) -> Outputs {
        let mut names = Vec::new();
        let mut vrs = Vec::new();
        let mut reads = ByType::default();
        for v in component.fmu.description().variables() {
            let Some(port) = Port::of(v).filter(|_| v.causality == Causality::Output) else {
                continue;
            };
            reads.typed(port).push(v.value_reference, names.len());
            names.push(format!("{}.{}", component.name, v.name));
            vrs.push(v.value_reference);
        }
        Outputs {
            names,
            vrs,
            real_runs: reads.real.position_runs(),
            reads,
        }
    }
}

/// Buffers for one call per type, reused every step: the values written (refilled each call),
/// and those read (their own, so that they keep their length).
#[derive(Debug, Default)]
struct Scratch {
    real: Vec<f64>,
    integer: Vec<i32>,
    boolean: Vec<bool>,
    read_real: Vec<f64>,
    read_integer: Vec<i32>,
    read_boolean: Vec<bool>,
}

pub struct Master {
    pub system: System,
    instances: Vec<Instance>,
    config: MasterConfig,
    /// steps taken: the time is config.start + n·step
    n: u64,
    /// per component: its recorded outputs, and their latest values
    output_table: Vec<Outputs>,
    outputs: Vec<Vec<f64>>,
    /// per link: index of its source in `outputs[from]`
    link_source: Vec<usize>,
    /// latest value carried by each link
    links: Vec<f64>,
    /// per component: (link, type) of each connected input, in the order of `writes`
    inputs: Vec<Vec<(usize, Port)>>,
    schedules: Vec<(usize, u32, Port, Schedule)>,
    /// per component, the value references its inputs are written to, by type, in the order
    /// `set_inputs` computes their values (fixed with the inputs and schedules)
    writes: Vec<ByType>,
    scratch: Scratch,
    /// wall time inside each component's FMI calls (set, step, get), for the benchmark
    fmu_seconds: Vec<f64>,
}

/// The first `n` entries of a read buffer the components share, grown when too short and never
/// shrunk: resizing it to each component's length in turn zeroed it on every step.
fn grown<T: Copy>(buffer: &mut Vec<T>, n: usize, zero: T) -> &mut [T] {
    if buffer.len() < n {
        buffer.resize(n, zero);
    }
    &mut buffer[..n]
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
            let (c, v) = system.resolve(&s.variable).map_err(err)?;
            let vr = v.value_reference;
            let Some(port) = Port::of(v) else {
                return Err(err(format!(
                    "schedule of {}: a String input cannot follow a schedule",
                    s.variable
                )));
            };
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
            resolved.push((c, vr, port, s.clone()));
        }
        let mut instances = Vec::new();
        for (ci, comp) in system.components.iter().enumerate() {
            let mut inst = comp.fmu.instantiate(&comp.name).map_err(|e| fmu_error(t0, e))?;
            inst.setup_experiment(t0, config.stop).map_err(|e| fmu_error(t0, e))?;
            // the settings, then each scheduled input at its schedule's value at the start: the
            // FMU initializes from them
            let mut starts = Vec::new();
            for (_, name, value) in settings.iter().filter(|s| s.0 == ci) {
                let v = comp.fmu.variable(name).map_err(|e| fmu_error(t0, e))?;
                let Some(port) = Port::of(v) else {
                    return Err(err(format!(
                        "{}.{name}: only Real, Integer and Boolean can be set",
                        comp.name
                    )));
                };
                starts.push((port, v.value_reference, *value));
            }
            starts.extend(
                resolved
                    .iter()
                    .filter(|s| s.0 == ci)
                    .map(|(_, vr, port, schedule)| (*port, *vr, schedule.value(t0))),
            );
            for (port, vr, x) in starts {
                // an Integer setting is integral already (`values::for_variable`); a schedule's
                // value is rounded, as at every step
                let r = match port {
                    Port::Real => inst.set_real(&[vr], &[x]),
                    Port::Integer => inst.set_integer(&[vr], &[x.round() as i32]),
                    Port::Boolean => inst.set_boolean(&[vr], &[x != 0.0]),
                };
                r.map_err(|e| fmu_error(t0, e))?;
            }
            inst.enter_initialization_mode().map_err(|e| fmu_error(t0, e))?;
            inst.exit_initialization_mode().map_err(|e| fmu_error(t0, e))?;
            instances.push(inst);
        }
        let output_table: Vec<Outputs> = system.components.iter().map(Outputs::of).collect();
        let link_source = system
            .links
            .iter()
            .map(|l| {
                output_table[l.from]
                    .vrs
                    .iter()
                    .position(|&v| v == l.from_vr)
                    .expect("a link starts at a recorded output")
            })
            .collect();
        let mut inputs = vec![Vec::new(); system.components.len()];
        let mut writes = vec![ByType::default(); system.components.len()];
        for (i, l) in system.links.iter().enumerate() {
            inputs[l.to].push((i, l.ty));
            writes[l.to].typed(l.ty).vrs.push(l.to_vr);
        }
        let outputs = output_table.iter().map(|o| vec![0.0; o.vrs.len()]).collect();
        let n_links = system.links.len();
        for &(c, vr, port, _) in &resolved {
            writes[c].typed(port).vrs.push(vr);
        }
        let mut m = Master {
            system,
            instances,
            config,
            n: 0,
            output_table,
            outputs,
            link_source,
            links: vec![0.0; n_links],
            inputs,
            schedules: resolved,
            writes,
            scratch: Scratch::default(),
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

    /// Latest recorded outputs of a component (order of [`Master::output_names`]; Integers as
    /// exact values, Booleans as 0 or 1).
    pub fn outputs(&self, c: usize) -> &[f64] {
        &self.outputs[c]
    }

    /// `component.variable` names of a component's recorded outputs: every Real, Integer,
    /// Boolean and Enumeration output, in the order of its model description.
    pub fn output_names(&self, c: usize) -> Vec<String> {
        self.output_table[c].names.clone()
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
        let (table, out) = (&self.output_table[c], &mut self.outputs[c]);
        let inst = &mut self.instances[c];
        let reads = &table.reads;
        let s = &mut self.scratch;
        let fail = |e| fmu_error(t, e);
        if let [(0, 0, n)] = table.real_runs[..] {
            // the Reals come first, in order: one `fmi2GetReal` straight into place
            inst.get_real(&reads.real.vrs, &mut out[..n]).map_err(fail)?;
        } else if !reads.real.vrs.is_empty() {
            let got = grown(&mut s.read_real, reads.real.vrs.len(), 0.0);
            inst.get_real(&reads.real.vrs, got).map_err(fail)?;
            for &(from, to, len) in &table.real_runs {
                out[to..to + len].copy_from_slice(&got[from..from + len]);
            }
        }
        if !reads.integer.vrs.is_empty() {
            let got = grown(&mut s.read_integer, reads.integer.vrs.len(), 0);
            inst.get_integer(&reads.integer.vrs, got).map_err(fail)?;
            for (&p, &x) in reads.integer.positions.iter().zip(&*got) {
                out[p] = x as f64;
            }
        }
        if !reads.boolean.vrs.is_empty() {
            let got = grown(&mut s.read_boolean, reads.boolean.vrs.len(), false);
            inst.get_boolean(&reads.boolean.vrs, got).map_err(fail)?;
            for (&p, &x) in reads.boolean.positions.iter().zip(&*got) {
                out[p] = x as u8 as f64;
            }
        }
        Ok(())
    }

    fn refresh_links_from(&mut self, c: usize) {
        for (i, l) in self.system.links.iter().enumerate() {
            if l.from == c {
                self.links[i] = self.outputs[c][self.link_source[i]];
            }
        }
    }

    fn set_inputs(&mut self, c: usize, t: f64) -> Result<(), RunError> {
        let s = &mut self.scratch;
        s.real.clear();
        s.integer.clear();
        s.boolean.clear();
        // a value per input, in the order of its type's list in `writes` (Integers and Booleans
        // travel as exact f64; a schedule's value is rounded for an Integer input)
        let mut put = |port: Port, x: f64| match port {
            Port::Real => s.real.push(x),
            Port::Integer => s.integer.push(x.round() as i32),
            Port::Boolean => s.boolean.push(x != 0.0),
        };
        for &(link, port) in &self.inputs[c] {
            put(port, self.links[link]);
        }
        for (sc, _, port, schedule) in &self.schedules {
            if *sc == c {
                put(*port, schedule.value(t));
            }
        }
        let (inst, writes) = (&mut self.instances[c], &self.writes[c]);
        let fail = |e| fmu_error(t, e);
        if !s.real.is_empty() {
            inst.set_real(&writes.real.vrs, &s.real).map_err(fail)?;
        }
        if !s.integer.is_empty() {
            inst.set_integer(&writes.integer.vrs, &s.integer).map_err(fail)?;
        }
        if !s.boolean.is_empty() {
            inst.set_boolean(&writes.boolean.vrs, &s.boolean).map_err(fail)?;
        }
        Ok(())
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

#[cfg(test)]
mod tests {
    use super::Typed;

    #[test]
    fn positions_group_into_runs_of_consecutive_places() {
        let mut t = Typed::default();
        for (vr, p) in [(7, 0), (8, 1), (9, 2), (3, 4), (4, 5), (1, 3), (0, 9)] {
            t.push(vr, p);
        }
        assert_eq!(t.position_runs(), vec![(0, 0, 3), (3, 4, 2), (5, 3, 1), (6, 9, 1)]);
        assert!(Typed::default().position_runs().is_empty());
    }
}
