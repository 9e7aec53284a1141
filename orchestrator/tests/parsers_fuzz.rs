//! Fuzzing the file parsers a user feeds: scenarios (TOML) and parameter sets (SSV). Arbitrary
//! text and mutations of the committed files give a value or an error, never a panic; what
//! parses keeps the checks a scenario promises.

use orchestrator::scenario::Scenario;
use orchestrator::ssv::ParameterSet;
use proptest::prelude::*;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn committed(dir: &str, ext: &str) -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(root().join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    out.sort();
    out
}

/// A committed file with bytes replaced, inserted or cut at random places (kept valid UTF-8).
fn mutated(files: Vec<String>) -> impl Strategy<Value = String> {
    let n = files.len();
    (
        0..n,
        proptest::collection::vec((any::<usize>(), 0u8..4, any::<char>()), 1..6),
    )
        .prop_map(move |(k, edits)| {
            let mut chars: Vec<char> = files[k].chars().collect();
            for (at, kind, c) in edits {
                if chars.is_empty() {
                    break;
                }
                let at = at % chars.len();
                match kind {
                    0 => chars[at] = c,
                    1 => chars.insert(at, c),
                    2 => {
                        chars.remove(at);
                    }
                    _ => chars.truncate(at),
                }
            }
            chars.into_iter().collect()
        })
}

fn check_scenario(text: &str) -> Result<(), TestCaseError> {
    if let Ok(s) = Scenario::parse(text, Path::new(".")) {
        prop_assert!(s.duration.is_finite() && s.duration > 0.0);
        prop_assert!(s.step > 0.0 && s.step <= s.duration);
        // the grid ends on the duration
        prop_assert!((s.steps() as f64 * s.step - s.duration).abs() <= 1e-9 * s.duration.max(1.0));
        for sch in &s.schedules {
            prop_assert!(sch.points.windows(2).all(|w| w[0].0 < w[1].0));
            prop_assert!(sch.value(s.start).is_finite());
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn scenario_text_parses_or_is_refused(text in ".{0,400}") {
        check_scenario(&text)?;
    }

    #[test]
    fn mutated_committed_scenarios_parse_or_are_refused(text in mutated(committed("scenarios", "toml"))) {
        check_scenario(&text)?;
    }

    #[test]
    fn scenarios_with_any_numbers_parse_or_are_refused(duration in any::<f64>(), step in any::<f64>(), start in any::<f64>()) {
        check_scenario(&format!("name = 'n'\nduration = {duration:?}\nstep = {step:?}\nstart = {start:?}\n"))?;
    }

    #[test]
    fn parameter_set_text_parses_or_is_refused(text in ".{0,400}") {
        let _ = ParameterSet::parse(&text);
    }

    #[test]
    fn mutated_committed_parameter_sets_parse_or_are_refused(text in mutated(committed("params/cpg", "ssv"))) {
        if let Ok(set) = ParameterSet::parse(&text) {
            prop_assert_eq!(set.values.len(), set.written.len());
            prop_assert!(set.values.iter().all(|(_, v)| v.is_finite()));
            let mut names: Vec<&String> = set.values.iter().map(|(n, _)| n).collect();
            names.sort();
            let before = names.len();
            names.dedup();
            prop_assert_eq!(before, names.len(), "a name twice");
        }
    }
}
