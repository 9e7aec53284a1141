//! `cpg.fmu`: the [`cpg_network::Network`] behind the project's FMI 2.0 layer.
//!
//! Variables, value references, units and bounds come from `modelDescription/cpg.xml` through
//! generated code ([`vr`], [`MODEL`]). The model reads its parameters and inputs from the
//! layer's value store at each step (tunable parameters take effect from the next step) and
//! writes every output at the end of the step.

use cpg_network::{
    CpgParams, Inputs, Network, Outputs, Params, ReflexParams, RgParams, SensorParams, StanceParams, Weights, CPGS,
};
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
    use tables::*;
    let cpg = |c: usize| CpgParams {
        pf_alpha: v.get(CPG_PF_ALPHA[c]),
        pf_theta: v.get(CPG_PF_THETA[c]),
        mn_alpha: v.get(CPG_MN_ALPHA[c]),
        mn_theta: v.get(CPG_MN_THETA[c]),
        w_ia: v.get(CPG_W_IA[c]),
        w_m: v.get(CPG_W_M[c]),
        phase: v.get(CPG_PHASE[c]),
        ia_theta: v.get(CPG_IA_THETA[c]),
    };
    Params {
        rg: RgParams {
            tau_m: v.get(vr::RG_TAU_M),
            tau_s: v.get(vr::RG_TAU_S),
            sigma_f: v.get(vr::RG_SIGMA_F),
            amplitude: v.get(vr::RG_AMPLITUDE),
            w_inh: v.get(vr::RG_W_INH),
            frequency: v.get(vr::RG_FREQUENCY),
            step: v.get(vr::RG_STEP),
            epsilon: v.get(vr::RG_EPSILON),
        },
        cpg: [0, 1, 2, 3].map(cpg),
        weights: Weights {
            hip1_fb: v.get(vr::HIP1_W_FB),
            hip1_ff: v.get(vr::HIP1_W_FF),
            hip1_gb: v.get(vr::HIP1_W_GB),
            hip1_gf: v.get(vr::HIP1_W_GF),
            hip2_sh1: v.get(vr::HIP2_W_SH1),
            hip2_gb: v.get(vr::HIP2_W_GB),
            hip2_gf: v.get(vr::HIP2_W_GF),
            knee_sh2_flex: v.get(vr::KNEE_W_SH2_FLEX),
            knee_sh2_ext: v.get(vr::KNEE_W_SH2_EXT),
            ankle_sh2: v.get(vr::ANKLE_W_SH2),
            ankle_fb: v.get(vr::ANKLE_W_FB),
            ankle_ff: v.get(vr::ANKLE_W_FF),
            ankle_gb: v.get(vr::ANKLE_W_GB),
            ankle_gf: v.get(vr::ANKLE_W_GF),
        },
        sensors: SensorParams {
            ia_alpha: v.get(vr::SN_IA_ALPHA),
            ground_alpha: v.get(vr::SN_GROUND_ALPHA),
            ground_theta: v.get(vr::SN_GROUND_THETA),
            ground_tau: v.get(vr::SN_GROUND_TAU),
            trunk_alpha: v.get(vr::SN_TRUNK_ALPHA),
            trunk_theta_back: v.get(vr::SN_TRUNK_THETA_BACK),
            trunk_theta_front: v.get(vr::SN_TRUNK_THETA_FRONT),
            body_weight: v.get(vr::SN_BODY_WEIGHT),
        },
        reflex: ReflexParams {
            enabled: v.flag(vr::REFLEX_ENABLED),
            gate_theta: v.get(vr::REFLEX_GATE_THETA),
            delay: [
                v.get(vr::REFLEX_DELAY_HIP),
                v.get(vr::REFLEX_DELAY_KNEE),
                v.get(vr::REFLEX_DELAY_ANKLE),
            ],
            sol_force: v.get(vr::REFLEX_SOL_FORCE),
            gas_force: v.get(vr::REFLEX_GAS_FORCE),
            vas_force: v.get(vr::REFLEX_VAS_FORCE),
            ta_length: v.get(vr::REFLEX_TA_LENGTH),
            ta_offset: v.get(vr::REFLEX_TA_OFFSET),
            sol_ta: v.get(vr::REFLEX_SOL_TA),
            vas_knee: v.get(vr::REFLEX_VAS_KNEE),
            vas_knee_offset: v.get(vr::REFLEX_VAS_KNEE_OFFSET),
            vas_contra: v.get(vr::REFLEX_VAS_CONTRA),
            trunk_kp: v.get(vr::REFLEX_TRUNK_KP),
            trunk_kd: v.get(vr::REFLEX_TRUNK_KD),
            trunk_ref: v.get(vr::REFLEX_TRUNK_REF),
            swing_init: v.get(vr::REFLEX_SWING_INIT),
            hfl_length: v.get(vr::REFLEX_HFL_LENGTH),
            hfl_offset: v.get(vr::REFLEX_HFL_OFFSET),
            ham_hfl: v.get(vr::REFLEX_HAM_HFL),
            ham_offset: v.get(vr::REFLEX_HAM_OFFSET),
            hfl_lean: v.get(vr::REFLEX_HFL_LEAN),
            glu_force: v.get(vr::REFLEX_GLU_FORCE),
            ham_force: v.get(vr::REFLEX_HAM_FORCE),
            swing_kp: v.get(vr::REFLEX_SWING_KP),
            swing_kd: v.get(vr::REFLEX_SWING_KD),
            swing_angle: v.get(vr::REFLEX_SWING_ANGLE),
            swing_speed_gain: v.get(vr::REFLEX_SWING_SPEED_GAIN),
            swing_offset_gain: v.get(vr::REFLEX_SWING_OFFSET_GAIN),
            swing_knee_kp: v.get(vr::REFLEX_SWING_KNEE_KP),
            swing_knee_kd: v.get(vr::REFLEX_SWING_KNEE_KD),
            swing_knee_angle: v.get(vr::REFLEX_SWING_KNEE_ANGLE),
            swing_knee_release: v.get(vr::REFLEX_SWING_KNEE_RELEASE),
            stumble_flexion: v.get(vr::REFLEX_STUMBLE_FLEXION),
            bfsh_gas: v.get(vr::REFLEX_BFSH_GAS),
            ta_swing_shift: v.get(vr::REFLEX_TA_SWING_SHIFT),
            vas_swing: v.get(vr::REFLEX_VAS_SWING),
            prestim: tables::PRESTIM.map(|c| c.map(|r| v.get(r))),
        },
        stance: StanceParams {
            load_on: v.get(vr::STANCE_LOAD_ON),
            load_off: v.get(vr::STANCE_LOAD_OFF),
            dwell: v.get(vr::STANCE_DWELL),
            swing_min: v.get(vr::STANCE_SWING_MIN),
            reset: v.flag(vr::RESET_ENABLED),
            reset_phase: v.get(vr::RESET_PHASE),
            reset_contra: v.flag(vr::RESET_CONTRA),
            keep_one: v.flag(vr::STANCE_KEEP_ONE),
        },
        gain: tables::GAIN.map(|c| c.map(|r| v.get(r))),
    }
}

/// The network's inputs from the FMU's input values.
pub fn inputs_from(v: &Values) -> Inputs {
    Inputs {
        mlr_alpha: v.get(vr::MLR_ALPHA),
        mlr_theta: v.get(vr::MLR_THETA),
        mlr_rhythm: v.get(vr::MLR_RHYTHM),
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
        Ok(CpgModel { network: None })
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
        if let Err(e) = net.set_params(params_from(values)) {
            return StepOutcome::Error(e.to_string());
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
