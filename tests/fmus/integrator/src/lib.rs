//! `integrator.fmu`, a test FMU for the master algorithms: y' = gain·u, integrated exactly with
//! the input held over the step (y ← y + gain·u·h). Two instances, x' = v and v' = −k·x, split a
//! linear oscillator whose exact solution the master's convergence tests know. `fail_at` makes a
//! step fail with fmi2Error, to test error handling mid-run.

use fmi2_export::{state, Context, Logger, Model, ModelInfo, StepOutcome, Values};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

#[derive(serde::Serialize, serde::Deserialize)]
pub struct Integrator {
    y: f64,
}

impl Model for Integrator {
    fn info() -> &'static ModelInfo {
        &MODEL
    }

    fn new(_: &Context) -> Result<Self, String> {
        Ok(Integrator { y: 0.0 })
    }

    fn initialize(&mut self, _t: f64, v: &mut Values, _: &Logger) -> Result<(), String> {
        self.y = v.get(vr::Y0);
        v.set(vr::Y, self.y);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, v: &mut Values, _: &Logger) -> StepOutcome {
        let fail_at = v.get(vr::FAIL_AT);
        if fail_at >= 0.0 && t >= fail_at - 1e-12 {
            return StepOutcome::Error(format!("asked to fail at t = {fail_at}"));
        }
        self.y += v.get(vr::GAIN) * v.get(vr::U) * h;
        v.set(vr::Y, self.y);
        StepOutcome::Ok
    }

    fn save(&self) -> Vec<u8> {
        state::encode(self)
    }

    fn restore(&mut self, bytes: &[u8], _: &Values) -> Result<(), String> {
        *self = state::decode(bytes)?;
        Ok(())
    }
}

fmi2_export::export_fmu!(Integrator);
