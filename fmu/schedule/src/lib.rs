//! `schedule.fmu`: a signal source. Each of its outputs `y1`…`y8` follows a table of up to 16
//! (time, value) points given as fixed parameters (`tableN.points`, `tableN.tK`, `tableN.vK`,
//! `tableN.linear`), evaluated by [`schedule_table::value`], the evaluation the master applies
//! to a scenario's schedules. After a step from t to t + h an output holds its table's value at
//! t + h (after initialization, at the start time), so a component that reads it over its next
//! step sees the value at that step's start, as the master's own schedules give it.
//! `gait pack SCENARIO` packs it into an SSP with the scenario's tables.

use fmi2_export::{state, Context, Logger, Model, ModelInfo, StepOutcome, Values};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

const CHANNELS: usize = 8;
const POINTS: usize = 16;

/// The value reference of a variable, found once by its name.
fn parameter(name: &str) -> u32 {
    MODEL
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("the model description has {name}"))
        .vr
}

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Table {
    linear: bool,
    points: Vec<(f64, f64)>,
}

#[derive(serde::Serialize, serde::Deserialize)]
pub struct Schedule {
    tables: Vec<Table>,
}

/// One output's value references: itself, its table's flag and length, and its (t, v) points.
struct Channel {
    output: u32,
    linear: u32,
    points: u32,
    table: Vec<(u32, u32)>,
}

struct Layout {
    channels: Vec<Channel>,
}

fn layout() -> &'static Layout {
    static LAYOUT: std::sync::OnceLock<Layout> = std::sync::OnceLock::new();
    LAYOUT.get_or_init(|| Layout {
        channels: (1..=CHANNELS)
            .map(|c| Channel {
                output: parameter(&format!("y{c}")),
                linear: parameter(&format!("table{c}.linear")),
                points: parameter(&format!("table{c}.points")),
                table: (1..=POINTS)
                    .map(|k| {
                        (
                            parameter(&format!("table{c}.t{k}")),
                            parameter(&format!("table{c}.v{k}")),
                        )
                    })
                    .collect(),
            })
            .collect(),
    })
}

impl Schedule {
    fn publish(&self, t: f64, v: &mut Values) {
        for (table, channel) in self.tables.iter().zip(&layout().channels) {
            v.set(channel.output, schedule_table::value(&table.points, table.linear, t));
        }
    }
}

impl Model for Schedule {
    fn info() -> &'static ModelInfo {
        &MODEL
    }

    fn new(_: &Context) -> Result<Self, String> {
        Ok(Schedule { tables: Vec::new() })
    }

    fn initialize(&mut self, t: f64, v: &mut Values, _: &Logger) -> Result<(), String> {
        let mut tables = Vec::new();
        for (c, channel) in layout().channels.iter().enumerate() {
            let n = v.get(channel.points) as usize;
            let table = Table {
                linear: v.flag(channel.linear),
                points: channel.table[..n].iter().map(|&(t, x)| (v.get(t), v.get(x))).collect(),
            };
            if let Some(why) = schedule_table::problem(&table.points) {
                return Err(format!("table{}: {why} (its first {n} points)", c + 1));
            }
            tables.push(table);
        }
        self.tables = tables;
        self.publish(t, v);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, v: &mut Values, _: &Logger) -> StepOutcome {
        self.publish(t + h, v);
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

fmi2_export::export_fmu!(Schedule);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_channel_has_its_output_and_table() {
        let l = layout();
        assert_eq!(l.channels.len(), CHANNELS);
        assert!(l.channels.iter().all(|c| c.table.len() == POINTS));
    }
}
