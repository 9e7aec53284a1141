//! `counter.fmu`, a test FMU with Integer and Boolean ports: each step adds `increment` to
//! `count` while `enabled`, `odd` says whether the count is odd, and `total` integrates
//! `scale·level` exactly with the input held over the step. Two instances wired count →
//! increment, odd → enabled and total → level test that the master connects and records every
//! type by value reference; the same FMU with its variables listed in another order (the
//! master's tests write it) tests that nothing is found by position.

use fmi2_export::{state, Context, Logger, Model, ModelInfo, StepOutcome, Values};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

#[derive(serde::Serialize, serde::Deserialize)]
pub struct Counter {
    count: i64,
    total: f64,
}

impl Counter {
    fn publish(&self, v: &mut Values) {
        v.set(vr::COUNT, self.count as f64);
        v.set(vr::ODD, (self.count.rem_euclid(2) == 1) as u8 as f64);
        v.set(vr::TOTAL, self.total);
    }
}

impl Model for Counter {
    fn info() -> &'static ModelInfo {
        &MODEL
    }

    fn new(_: &Context) -> Result<Self, String> {
        Ok(Counter { count: 0, total: 0.0 })
    }

    fn initialize(&mut self, _t: f64, v: &mut Values, _: &Logger) -> Result<(), String> {
        self.count = v.get(vr::START_COUNT) as i64;
        self.total = 0.0;
        self.publish(v);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, v: &mut Values, _: &Logger) -> StepOutcome {
        if v.flag(vr::ENABLED) {
            let next = self.count + v.get(vr::INCREMENT) as i64;
            if next.unsigned_abs() > i32::MAX as u64 {
                return StepOutcome::Error(format!("count {next} overflows a 32-bit Integer"));
            }
            self.count = next;
        }
        self.total += v.get(vr::SCALE) * v.get(vr::LEVEL) * h;
        self.publish(v);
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

fmi2_export::export_fmu!(Counter);
