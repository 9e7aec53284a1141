//! `cpg.fmu`: the [`cpg_network::Network`] behind the project's FMI 2.0 layer.
//!
//! Variables, value references, units and bounds come from `modelDescription/cpg.toml` through
//! generated code ([`vr`], [`MODEL`]). The model reads its parameters and inputs from the
//! layer's value store at each step (tunable parameters take effect from the next step) and
//! writes every output at the end of the step.

use cpg_network::{Inputs, Network, Outputs, Params, CPGS};
use fmi2_export::{state, Context, Logger, Model, ModelInfo, StepOutcome, Values};
use serde::{Deserialize, Serialize};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// Value references per side / CPG / half-centre, generated from the XML.
mod tables {
    use super::vr;
    include!(concat!(env!("OUT_DIR"), "/tables.rs"));
}

/// The CPG network as an FMI model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CpgModel {
    /// Built at initialization.
    network: Option<Network>,
    /// the parameter values the network last took (in `PARAMETER_VRS` order): a step rebuilds
    /// and validates the parameters only when an importer changed a tunable one (doing it every
    /// step was 30 % of a step; a set is checked when it is made, `Model::check`). Not saved: a
    /// restored state takes its parameters afresh.
    #[serde(skip)]
    applied: Vec<f64>,
}

fn per_half(v: &Values, table: &[[[u32; 2]; 4]; 2]) -> [[[f64; 2]; 4]; 2] {
    table.map(|cpgs| cpgs.map(|halves| halves.map(|r| v.get(r))))
}

/// As [`per_half`] for inputs that exist for some groups only; `absent` for the others.
fn some_per_half(v: &Values, table: &[[[Option<u32>; 2]; 4]; 2], absent: f64) -> [[[f64; 2]; 4]; 2] {
    table.map(|cpgs| cpgs.map(|halves| halves.map(|r| r.map_or(absent, |r| v.get(r)))))
}

fn write_per_half(v: &mut Values, table: &[[[u32; 2]; 4]; 2], x: &[[[f64; 2]; 4]; 2]) {
    for (t, x) in table.iter().flatten().flatten().zip(x.iter().flatten().flatten()) {
        v.set(*t, *x);
    }
}

/// The network's parameters from the FMU's parameter values.
pub fn params_from(v: &Values) -> Params {
    let mut p = Params::default();
    for (i, &r) in tables::PARAMETER_VRS.iter().enumerate() {
        p.set(i, v.get(r));
    }
    p
}

/// The network's inputs from the FMU's input values.
pub fn inputs_from(v: &Values) -> Inputs {
    Inputs {
        mlr_alpha: v.get(vr::MLR_ALPHA),
        mlr_theta: v.get(vr::MLR_THETA),
        mlr_rhythm: v.get(vr::MLR_RHYTHM),
        mlr_speed: v.get(vr::MLR_SPEED),
        trunk_pitch: v.get(vr::TRUNK_PITCH),
        heel_force: tables::HEEL_FORCE.map(|r| v.get(r)),
        toe_force: tables::TOE_FORCE.map(|r| v.get(r)),
        fiber_velocity: per_half(v, &tables::FIBER_VELOCITY),
        force: some_per_half(v, &tables::FORCE, 0.0),
        fiber_length: some_per_half(v, &tables::FIBER_LENGTH, 1.0),
        knee_angle: tables::KNEE_ANGLE.map(|r| v.get(r)),
        knee_speed: tables::KNEE_SPEED.map(|r| v.get(r)),
        trunk_pitch_speed: v.get(vr::TRUNK_PITCH_SPEED),
        hip_angle: tables::HIP_ANGLE.map(|r| v.get(r)),
        hip_speed: tables::HIP_SPEED.map(|r| v.get(r)),
        forward_speed: v.get(vr::PELVIS_FORWARD_SPEED),
        com_x: v.get(vr::COM_X),
        ankle_x: tables::ANKLE_X.map(|r| v.get(r)),
    }
}

fn write_outputs(o: &Outputs, v: &mut Values) {
    write_per_half(v, &tables::EXCITATION, &o.excitation);
    write_per_half(v, &tables::RG, &o.rg);
    write_per_half(v, &tables::PF, &o.pf);
    write_per_half(v, &tables::MN, &o.mn);
    write_per_half(v, &tables::IA, &o.ia);
    write_per_half(v, &tables::REFLEX, &o.reflex);
    for side in 0..2 {
        v.set(tables::STANCE[side], o.stance[side]);
        v.set(tables::KNEE_BFSH_EXCITATION[side], o.bfsh_excitation[side]);
        v.set(tables::GB[side], o.gb[side]);
        v.set(tables::GF[side], o.gf[side]);
    }
    v.set(vr::FB, o.fb);
    v.set(vr::FF, o.ff);
    v.set(vr::RG_LEARNED_FREQUENCY, o.learned_frequency);
}

impl Model for CpgModel {
    fn info() -> &'static ModelInfo {
        &MODEL
    }

    fn new(_: &Context) -> Result<Self, String> {
        Ok(CpgModel {
            network: None,
            applied: Vec::new(),
        })
    }

    fn initialize(&mut self, _start: f64, values: &mut Values, log: &Logger) -> Result<(), String> {
        let net = Network::new(params_from(values), &inputs_from(values)).map_err(|e| e.to_string())?;
        match net.limit_cycle() {
            Some(c) => log.event(&format!("RG limit cycle: period {:.6} s", c.period)),
            None => log.warning("the RG parameters give a damped cell: no self-sustained rhythm"),
        }
        write_outputs(net.outputs(), values);
        self.network = Some(net);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, values: &mut Values, _log: &Logger) -> StepOutcome {
        let Some(net) = self.network.as_mut() else {
            return StepOutcome::Error("the network was not initialized".into());
        };
        let unchanged = self.applied.len() == tables::PARAMETER_VRS.len()
            && tables::PARAMETER_VRS
                .iter()
                .zip(&self.applied)
                .all(|(&r, &x)| values.get(r).to_bits() == x.to_bits());
        if !unchanged {
            if let Err(e) = net.set_params(params_from(values)) {
                return StepOutcome::Error(e.to_string());
            }
            self.applied = tables::PARAMETER_VRS.iter().map(|&r| values.get(r)).collect();
        }
        if let Err(e) = net.step(&inputs_from(values), h) {
            return StepOutcome::Error(e.to_string());
        }
        write_outputs(net.outputs(), values);
        StepOutcome::Ok
    }

    fn check(values: &Values) -> Result<(), String> {
        params_from(values).validate().map_err(|e| e.to_string())
    }

    fn save(&self) -> Vec<u8> {
        state::encode(self)
    }

    fn restore(&mut self, bytes: &[u8], _values: &Values) -> Result<(), String> {
        *self = state::decode(bytes)?;
        Ok(())
    }
}

fmi2_export::export_fmu!(CpgModel);

/// Names of the four CPG types, re-exported for tools.
pub const CPG_NAMES: [&str; 4] = CPGS;

#[cfg(test)]
mod tests;
