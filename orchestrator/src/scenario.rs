//! Scenarios as files (TOML): duration, communication step, coupling scheme, parameter sets and
//! schedules for any input.
//!
//! ```toml
//! name = "freezing"
//! duration = 12.0
//! [parameters]            # SSP parameter sets per component (paths relative to the file)
//! cpg = "../params/cpg/default.ssv"
//! [[schedule]]
//! variable = "cpg.mlr.theta"
//! kind = "piecewise-constant"   # or "piecewise-linear"
//! points = [[0.0, 0.0], [3.0, 5.0], [7.0, 0.0]]
//! ```
//!
//! A scenario may extend another: `base = "freezing.toml"` (relative to the file) takes every
//! field of that scenario, and the file's own fields override them. The tables `[parameters]`
//! and `[set]` are merged name by name; any other field, `[[schedule]]` included, is replaced
//! whole. A variant without a `name` is named after its file.

use crate::values::Written;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Scheme {
    /// components in the SSD's order, each seeing the outputs its predecessors just produced
    #[default]
    GaussSeidel,
    /// all components from the outputs at the start of the step
    Jacobi,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ScheduleKind {
    PiecewiseConstant,
    PiecewiseLinear,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Schedule {
    /// `component.variable`
    pub variable: String,
    pub kind: ScheduleKind,
    /// (time, value), times increasing
    pub points: Vec<(f64, f64)>,
}

impl Schedule {
    /// Value at `t`: constant before the first and after the last point ([`schedule_table`],
    /// the evaluation `schedule.fmu` shares).
    pub fn value(&self, t: f64) -> f64 {
        schedule_table::value(&self.points, self.kind == ScheduleKind::PiecewiseLinear, t)
    }

    fn check(&self) -> Result<(), String> {
        match schedule_table::problem(&self.points) {
            Some(why) => Err(format!("schedule of {}: {why}", self.variable)),
            None => Ok(()),
        }
    }
}

/// The cpg FMU's input of the requested walking speed.
pub const SPEED_INPUT: &str = "cpg.mlr.speed";

/// A walking speed requested over [from, to) (s, m/s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SpeedRequest {
    pub from: f64,
    pub to: f64,
    pub speed: f64,
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub duration: f64,
    #[serde(default = "default_step")]
    pub step: f64,
    #[serde(default)]
    pub start: f64,
    #[serde(default)]
    pub scheme: Scheme,
    /// where the connected inputs start: `from-outputs` (default) or `zero`, as fmpy's
    /// `simulate_ssp` starts them (`gait run --zero-initial-inputs` asks for it too)
    #[serde(default)]
    pub initial_inputs: crate::master::InitialInputs,
    /// component → .ssv file
    #[serde(default)]
    pub parameters: BTreeMap<String, PathBuf>,
    /// `component.parameter` → value, applied after the parameter sets (a Boolean parameter
    /// takes `true`/`false` or 1/0; checked against the variable's type when applied)
    #[serde(default, deserialize_with = "numbers_or_flags")]
    pub set: BTreeMap<String, Written>,
    #[serde(default, rename = "schedule")]
    pub schedules: Vec<Schedule>,
}

/// The most communication steps a scenario may take (11.6 days at 1 ms): beyond it the step
/// count would not fit the counters, and no run is meant to be that long.
const MAX_STEPS: f64 = 1e9;

fn default_step() -> f64 {
    1e-3
}

/// `[set]` values: numbers (integers kept as such), or `true`/`false` for Boolean parameters.
fn numbers_or_flags<'de, D: serde::Deserializer<'de>>(d: D) -> Result<BTreeMap<String, Written>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Value {
        Integer(i64),
        Number(f64),
        Flag(bool),
    }
    let raw = BTreeMap::<String, Value>::deserialize(d)?;
    Ok(raw
        .into_iter()
        .map(|(k, v)| match v {
            Value::Integer(x) => (k, Written::Integer(x as f64)),
            Value::Number(x) => (k, Written::Number(x)),
            Value::Flag(b) => (k, Written::Flag(b)),
        })
        .collect())
}

/// `dir/path` with each `name/..` folded away, so that a path written relative to a file
/// reads as the same path however the files name each other (`scenarios/search/../../params/x`
/// is `params/x`). Lexical: a `..` after a symbolic link would be folded as after a folder.
pub fn joined(dir: &Path, path: &str) -> PathBuf {
    use std::path::Component;
    let mut out = PathBuf::new();
    for c in dir.join(path).components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.components().next_back(), Some(Component::Normal(_))) => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

/// How deep `base` chains may go: deeper is a cycle or a mistake.
pub(crate) const MAX_BASES: usize = 16;

/// The fields of a scenario file with its `base` chain applied, and its parameter paths made
/// relative to the working folder (each path is relative to the file that names it).
fn resolved_table(text: &str, dir: &Path, depth: usize) -> Result<toml::Table, String> {
    let mut own: toml::Table = toml::from_str(text).map_err(|e| format!("not a scenario: {e}"))?;
    if let Some(toml::Value::Table(parameters)) = own.get_mut("parameters") {
        for (_, v) in parameters.iter_mut() {
            if let toml::Value::String(p) = v {
                if Path::new(p.as_str()).is_relative() {
                    let joined = joined(dir, p.as_str()).display().to_string();
                    *v = toml::Value::String(joined);
                }
            }
        }
    }
    let Some(base) = own.remove("base") else {
        return Ok(own);
    };
    let toml::Value::String(base) = base else {
        return Err(format!("base = {base}: expected the path of a scenario file"));
    };
    if depth >= MAX_BASES {
        return Err(format!(
            "base {base:?}: more than {MAX_BASES} scenarios extend each other (a cycle?)"
        ));
    }
    let file = joined(dir, &base);
    let base_text =
        std::fs::read_to_string(&file).map_err(|e| format!("base {base:?}: cannot read {}: {e}", file.display()))?;
    let mut merged = resolved_table(&base_text, file.parent().unwrap_or(Path::new(".")), depth + 1)
        .map_err(|e| format!("base {}: {e}", file.display()))?;
    // a variant is not its base: without a name of its own it takes its file's
    merged.remove("name");
    overlay(&mut merged, own, &["parameters", "set"]);
    Ok(merged)
}

/// A file's own fields over its base's (`base = …` of a scenario or a recipe): the tables named
/// in `merged_by_name` are merged name by name, every other field is replaced whole.
pub(crate) fn overlay(base: &mut toml::Table, own: toml::Table, merged_by_name: &[&str]) {
    for (key, value) in own {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(into)), toml::Value::Table(over)) if merged_by_name.contains(&key.as_str()) => {
                into.extend(over)
            }
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

impl Scenario {
    /// A scenario from its text; `base` is the folder its relative paths start from.
    pub fn parse(text: &str, base: &Path) -> Result<Scenario, String> {
        Self::parse_named(text, base, None)
    }

    /// As [`Scenario::parse`], with the name a variant without one takes.
    fn parse_named(text: &str, base: &Path, file_name: Option<&str>) -> Result<Scenario, String> {
        let mut table = resolved_table(text, base, 0)?;
        if let (None, Some(name)) = (table.get("name"), file_name) {
            table.insert("name".into(), toml::Value::String(name.into()));
        }
        let s: Scenario = table.try_into().map_err(|e| format!("not a scenario: {e}"))?;
        if !(s.duration.is_finite() && s.duration > 0.0) {
            return Err(format!("duration {} must be a finite number > 0", s.duration));
        }
        if !(s.step.is_finite() && s.step > 0.0 && s.step <= s.duration) {
            return Err(format!("step {} must be > 0 and at most the duration", s.step));
        }
        // the run ends on its grid: a step that does not divide the duration would overshoot
        // the stop time at the last step (and the FMUs refuse that)
        let n = (s.duration / s.step).round();
        if n > MAX_STEPS {
            return Err(format!(
                "duration {} over step {} gives {n:e} steps: at most {MAX_STEPS:e}",
                s.duration, s.step
            ));
        }
        if (n * s.step - s.duration).abs() > 1e-9 * s.duration.max(1.0) {
            return Err(format!(
                "step {} does not divide the duration {} ({} steps): choose a step of {} or a duration of {}",
                s.step,
                s.duration,
                s.duration / s.step,
                s.duration / n.max(1.0),
                n.max(1.0) * s.step
            ));
        }
        if !s.start.is_finite() {
            return Err(format!("start {} is not finite", s.start));
        }
        for sch in &s.schedules {
            sch.check()?;
        }
        for (k, v) in &s.set {
            if !v.number().is_finite() {
                return Err(format!("set {k} = {v}: not a finite number"));
            }
        }
        Ok(s)
    }

    /// Read a scenario file (and the scenarios it extends).
    pub fn read(path: &Path) -> Result<Scenario, String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("cannot read scenario {}: {e}", path.display()))?;
        let base = path.parent().unwrap_or(Path::new("."));
        let stem = path.file_stem().and_then(|s| s.to_str());
        Self::parse_named(&text, base, stem).map_err(|e| format!("scenario {}: {e}", path.display()))
    }

    /// Where the gait metrics start: 2 s in (the start transient excluded), or a third of a
    /// shorter run.
    pub fn scoring_window_start(&self) -> f64 {
        self.start + (2.0f64).min(self.duration / 3.0)
    }

    /// Where the scenario holds `cpg.mlr.theta` at 1 or more (its freezing command), exactly:
    /// the value can only cross 1 at a schedule point or, when linear, inside a segment.
    pub fn freeze_windows(&self) -> Vec<(f64, f64)> {
        let (start, end) = (self.start, self.start + self.duration);
        let mut out = Vec::new();
        for s in self.schedules.iter().filter(|s| s.variable == "cpg.mlr.theta") {
            let mut cuts = vec![start, end];
            for (i, &(t, v)) in s.points.iter().enumerate() {
                cuts.push(t);
                if let (ScheduleKind::PiecewiseLinear, Some(&(t1, v1))) = (s.kind, s.points.get(i + 1)) {
                    if (v - 1.0) * (v1 - 1.0) < 0.0 {
                        cuts.push(t + (1.0 - v) * (t1 - t) / (v1 - v));
                    }
                }
            }
            cuts.retain(|t| (start..=end).contains(t));
            cuts.sort_by(f64::total_cmp);
            cuts.dedup();
            for w in cuts.windows(2) {
                let on = s.value(0.5 * (w[0] + w[1])) >= 1.0;
                match out.last_mut() {
                    Some((_, b)) if on && *b == w[0] => *b = w[1],
                    _ if on => out.push((w[0], w[1])),
                    _ => {}
                }
            }
        }
        out
    }

    /// The walking speeds the scenario requests of the speed layer (`cpg.mlr.speed`), each over
    /// the time it holds: a value in `[set]` over the whole run, or the constant pieces of a
    /// schedule (a linear ramp between two values is a transition, no request).
    pub fn speed_requests(&self) -> Vec<SpeedRequest> {
        let (start, end) = (self.start, self.start + self.duration);
        let Some(s) = self.schedules.iter().find(|s| s.variable == SPEED_INPUT) else {
            return match self.set.get(SPEED_INPUT) {
                Some(v) => vec![SpeedRequest {
                    from: start,
                    to: end,
                    speed: v.number(),
                }],
                None => Vec::new(),
            };
        };
        let mut cuts: Vec<f64> = s
            .points
            .iter()
            .map(|p| p.0)
            .filter(|t| *t > start && *t < end)
            .collect();
        cuts.insert(0, start);
        cuts.push(end);
        let mut out: Vec<SpeedRequest> = Vec::new();
        for w in cuts.windows(2) {
            let speed = s.value(0.5 * (w[0] + w[1]));
            let constant = s.kind == ScheduleKind::PiecewiseConstant || s.value(w[0]) == s.value(w[1]);
            match out.last_mut() {
                Some(r) if constant && r.to == w[0] && r.speed == speed => r.to = w[1],
                _ if constant => out.push(SpeedRequest {
                    from: w[0],
                    to: w[1],
                    speed,
                }),
                _ => {}
            }
        }
        out
    }

    /// `gait run --params component=file.ssv` (a component's set replaced) and `--set
    /// component.variable=value` (values on top of the scenario's; a name given twice is
    /// refused).
    pub fn override_with(&mut self, sets: &[String], values: &[String]) -> Result<(), String> {
        for p in sets {
            let (component, file) = p
                .split_once('=')
                .filter(|(c, f)| !c.is_empty() && !f.is_empty())
                .ok_or_else(|| format!("--params {p:?}: expected component=file.ssv"))?;
            self.parameters.insert(component.to_string(), PathBuf::from(file));
        }
        let mut named = std::collections::BTreeSet::new();
        for v in values {
            let name = v.split_once('=').map_or(v.as_str(), |(n, _)| n.trim());
            if !named.insert(name.to_string()) {
                return Err(format!("--set {name} is given twice: say which value you mean"));
            }
            self.set_value(v)?;
        }
        Ok(())
    }

    /// Set one value on top of the scenario's `[set]` (`gait run --set`): `component.variable=value`,
    /// the value a finite number or `true`/`false`. Whether the variable exists is checked when
    /// the system is built.
    pub fn set_value(&mut self, spec: &str) -> Result<(), String> {
        let (name, value) = spec
            .split_once('=')
            .filter(|(n, _)| n.contains('.'))
            .ok_or_else(|| format!("--set {spec:?}: expected component.variable=value"))?;
        let v = Written::parse(value).ok_or_else(|| {
            format!(
                "--set {spec:?}: {:?} is not a finite number or true/false",
                value.trim()
            )
        })?;
        self.set.insert(name.trim().to_string(), v);
        Ok(())
    }

    /// Number of communication steps: the grid is start + n·step, n = 0..steps (the step
    /// divides the duration, as [`Scenario::parse`] checks).
    pub fn steps(&self) -> usize {
        (self.duration / self.step).round() as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_value_overrides_the_scenario_and_bad_ones_are_named() {
        let mut s = Scenario::parse(
            "name = 's'\nduration = 1.0\n[set]\n'body.harness.drop' = 0.1",
            Path::new("."),
        )
        .unwrap();
        s.set_value("body.harness.drop=0.02").unwrap();
        s.set_value("cpg.reflex.enabled=false").unwrap();
        assert_eq!(s.set["body.harness.drop"], Written::Number(0.02));
        assert_eq!(s.set["cpg.reflex.enabled"], Written::Flag(false));
        for (bad, named) in [
            ("drop=1", "component.variable"),
            ("body.x=NaN", "NaN"),
            ("body.x=fast", "fast"),
            ("body.x", "expected"),
        ] {
            let e = s.set_value(bad).unwrap_err();
            assert!(e.contains(named), "{bad}: {e}");
        }
    }

    #[test]
    fn a_scenario_may_start_its_inputs_at_zero_as_fmpy_does() {
        use crate::master::InitialInputs::{FromOutputs, Zero};
        let parse = |extra: &str| Scenario::parse(&format!("name = 's'\nduration = 1.0\n{extra}"), Path::new("."));
        assert_eq!(parse("").unwrap().initial_inputs, FromOutputs);
        assert_eq!(parse("initial_inputs = 'zero'").unwrap().initial_inputs, Zero);
        let e = parse("initial_inputs = 'none'").unwrap_err();
        assert!(e.contains("none"), "{e}");
        // a run option or the scenario: either asks for zero
        assert_eq!(FromOutputs.or_zero(FromOutputs), FromOutputs);
        assert_eq!(FromOutputs.or_zero(Zero), Zero);
        assert_eq!(Zero.or_zero(FromOutputs), Zero);
    }

    #[test]
    fn schedules_hold_or_interpolate() {
        let s = Schedule {
            variable: "a.b".into(),
            kind: ScheduleKind::PiecewiseConstant,
            points: vec![(0.0, 0.0), (3.0, 5.0), (7.0, 0.0)],
        };
        assert_eq!(
            [
                s.value(-1.0),
                s.value(2.9),
                s.value(3.0),
                s.value(6.99),
                s.value(7.0),
                s.value(9.0)
            ],
            [0.0, 0.0, 5.0, 5.0, 0.0, 0.0]
        );
        let l = Schedule {
            kind: ScheduleKind::PiecewiseLinear,
            ..s
        };
        assert_eq!([l.value(1.5), l.value(5.0), l.value(8.0)], [2.5, 2.5, 0.0]);
    }

    #[test]
    fn bad_scenarios_are_named() {
        let base = Path::new(".");
        assert!(Scenario::parse("name = 'x'\nduration = -1.0", base)
            .unwrap_err()
            .contains("duration -1"));
        assert!(Scenario::parse("name = 'x'\nduration = 1.0\nstep = 0.0", base)
            .unwrap_err()
            .contains("step 0"));
        let e = Scenario::parse("name = 'x'\nduration = 1.0\n[[schedule]]\nvariable = 'a.b'\nkind = 'piecewise-linear'\npoints = [[1.0, 0.0], [0.5, 1.0]]", base);
        assert!(e.unwrap_err().contains("times must increase"));
        assert!(Scenario::parse("name = 'x'\nduration = 1.0\nspeed = 3", base)
            .unwrap_err()
            .contains("speed"));
        assert!(Scenario::parse("name = 'x'\nduration = 1.0\n[set]\n'cpg.a' = 'on'", base).is_err());
    }

    #[test]
    fn a_step_must_divide_the_duration() {
        let base = Path::new(".");
        let e = Scenario::parse("name = 'x'\nduration = 1.0\nstep = 0.003", base).unwrap_err();
        assert!(e.contains("step 0.003 does not divide the duration 1"), "{e}");
        let s = Scenario::parse("name = 'x'\nduration = 1.2\nstep = 0.3", base).unwrap();
        assert_eq!(s.steps(), 4);
        assert_eq!(
            Scenario::parse("name = 'x'\nduration = 6.0", base).unwrap().steps(),
            6000
        );
        let e = Scenario::parse("name = 'x'\nduration = 1e300\nstep = 1e200", base).unwrap_err();
        assert!(e.contains("steps: at most"), "{e}");
    }

    #[test]
    fn joined_paths_fold_parent_steps() {
        let j = |d: &str, p: &str| joined(Path::new(d), p).display().to_string();
        assert_eq!(j("scenarios/search", "../../params/x.ssv"), "params/x.ssv");
        assert_eq!(j(".", "a.toml"), "a.toml");
        assert_eq!(j("", "../a.toml"), "../a.toml");
        assert_eq!(j("a", "/abs/b"), "/abs/b");
        assert_eq!(j("a", ".."), ".");
    }

    #[test]
    fn freeze_windows_are_exact() {
        let sc = |kind: &str, pts: &str| {
            Scenario::parse(
                &format!("name = 'f'\nduration = 12.0\n[[schedule]]\nvariable = 'cpg.mlr.theta'\nkind = '{kind}'\npoints = {pts}"),
                Path::new("."),
            )
            .unwrap()
        };
        assert_eq!(
            sc("piecewise-constant", "[[0.0, 0.0], [3.0, 5.0], [7.0, 0.0]]").freeze_windows(),
            vec![(3.0, 7.0)]
        );
        assert_eq!(
            sc("piecewise-linear", "[[2.0, 0.0], [4.0, 2.0], [8.0, 2.0], [10.0, 0.0]]").freeze_windows(),
            vec![(3.0, 9.0)]
        );
    }

    #[test]
    fn speed_requests_are_the_constant_pieces_of_the_requested_speed() {
        let sc = |body: &str| Scenario::parse(&format!("name = 's'\nduration = 20.0\n{body}"), Path::new(".")).unwrap();
        let r = |from: f64, to: f64, speed: f64| SpeedRequest { from, to, speed };
        assert_eq!(sc("").speed_requests(), vec![]);
        assert_eq!(
            sc("[set]\n'cpg.mlr.speed' = 1.3").speed_requests(),
            vec![r(0.0, 20.0, 1.3)]
        );
        let steps = "[[schedule]]\nvariable = 'cpg.mlr.speed'\nkind = 'piecewise-constant'\npoints = [[0.0, 0.8], [5.0, 1.0], [10.0, 1.0], [15.0, 1.6]]";
        assert_eq!(
            sc(steps).speed_requests(),
            vec![r(0.0, 5.0, 0.8), r(5.0, 15.0, 1.0), r(15.0, 20.0, 1.6)]
        );
        // a ramp is a transition between two requests
        let ramp = "[[schedule]]\nvariable = 'cpg.mlr.speed'\nkind = 'piecewise-linear'\npoints = [[0.0, 1.0], [8.0, 1.0], [10.0, 1.4]]";
        assert_eq!(sc(ramp).speed_requests(), vec![r(0.0, 8.0, 1.0), r(10.0, 20.0, 1.4)]);
    }

    #[test]
    fn a_scenario_extends_its_base() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        std::fs::write(
            dir.path().join("base.toml"),
            "name = 'b'\nduration = 2.0\nstep = 0.002\n[parameters]\ncpg = 'p/cpg.ssv'\nbody = 'p/body.ssv'\n\
             [set]\n'body.a' = 1.0\n'body.b' = 2.0\n[[schedule]]\nvariable = 'cpg.mlr.theta'\nkind = 'piecewise-constant'\npoints = [[0.0, 5.0]]",
        )
        .unwrap();
        let variant = dir.path().join("sub/variant.toml");
        std::fs::write(
            &variant,
            "base = '../base.toml'\nduration = 4.0\n[parameters]\ncpg = 'other.ssv'\n[set]\n'body.b' = 3.0\n'body.c' = true",
        )
        .unwrap();
        let s = Scenario::read(&variant).unwrap();
        assert_eq!((s.name.as_str(), s.duration, s.step), ("variant", 4.0, 0.002));
        // each path relative to the file that names it; tables merged name by name
        assert_eq!(s.parameters["cpg"], dir.path().join("sub/other.ssv"));
        assert_eq!(s.parameters["body"], dir.path().join("p/body.ssv"));
        let set: Vec<(&str, Written)> = s.set.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        assert_eq!(
            set,
            [
                ("body.a", Written::Number(1.0)),
                ("body.b", Written::Number(3.0)),
                ("body.c", Written::Flag(true))
            ]
        );
        assert_eq!(s.freeze_windows(), vec![(0.0, 4.0)]);
        // a base that extends itself is refused, not followed forever
        std::fs::write(dir.path().join("loop.toml"), "base = 'loop.toml'\nname = 'l'").unwrap();
        let e = Scenario::read(&dir.path().join("loop.toml")).unwrap_err();
        assert!(e.contains("extend each other"), "{e}");
        let e = Scenario::parse("base = 'missing.toml'", dir.path()).unwrap_err();
        assert!(e.contains("missing.toml"), "{e}");
    }

    #[test]
    fn set_takes_numbers_and_flags() {
        let s = Scenario::parse(
            "name = 'x'\nduration = 1.0\n[set]\n'cpg.a' = true\n'cpg.b' = false\n'cpg.c' = 2\n'cpg.d' = 0.5",
            Path::new("."),
        )
        .unwrap();
        let v: Vec<Written> = s.set.values().copied().collect();
        assert_eq!(
            v,
            [
                Written::Flag(true),
                Written::Flag(false),
                Written::Integer(2.0),
                Written::Number(0.5)
            ]
        );
    }
}
