//! `gait optimize` on the real coupled system and its bad input (needs the packaged FMUs).

use orchestrator::optimize::problem::{ProblemSpec, Setup};
use orchestrator::optimize::{
    best_parameter_set, expand_parameter_files, problem, search, Also, Problem, SearchOptions,
};
use orchestrator::run::{run, RunOptions};
use orchestrator::scenario::Scenario;
use std::path::{Path, PathBuf};

mod common;
use common::{fmu_dir, root};

fn reference() -> PathBuf {
    root().join("data/gait/kinematics_winter_normal_cadence.csv")
}

/// A 1 s scenario on the default set.
fn short_scenario() -> Scenario {
    Scenario::parse(
        "name = 'short'\nduration = 1.0\n[parameters]\ncpg = '../params/cpg/default.ssv'",
        &root().join("scenarios"),
    )
    .unwrap()
}

fn short_problem(params: Option<Vec<String>>, bounds: &[(String, f64, f64)]) -> Result<Problem, String> {
    problem_for(short_scenario(), params, bounds)
}

/// The search problem of a scenario on the committed system and reference.
fn problem_for(sc: Scenario, params: Option<Vec<String>>, bounds: &[(String, f64, f64)]) -> Result<Problem, String> {
    problem_for_also(sc, params, bounds, &[])
}

/// The same with extra starts or scenarios.
fn problem_for_also(
    sc: Scenario,
    params: Option<Vec<String>>,
    bounds: &[(String, f64, f64)],
    also: &[Also],
) -> Result<Problem, String> {
    problem_from(sc, params, bounds, also, &[])
}

/// The same from the sets `start_sets` (`--start`).
fn problem_from(
    sc: Scenario,
    params: Option<Vec<String>>,
    bounds: &[(String, f64, f64)],
    also: &[Also],
    start_sets: &[(String, PathBuf)],
) -> Result<Problem, String> {
    let spec = ProblemSpec {
        params,
        bounds: bounds.to_vec(),
        also: also.to_vec(),
        start_sets: start_sets.to_vec(),
        ..ProblemSpec::of(sc)
    };
    problem(spec, &setup(&reference()))
}

/// The committed system and FMUs with this human reference.
fn setup(reference: &Path) -> Setup {
    Setup::given(&root().join("system/SystemStructure.ssd"), &fmu_dir(), reference)
}

fn opts(out: &Path, generations: u64, resume: bool) -> SearchOptions {
    SearchOptions {
        generations,
        population: Some(4),
        sigma: 0.3,
        seed: 3,
        workers: 2,
        out: out.to_path_buf(),
        resume,
        recipe: None,
    }
}

fn run_options(out: &Path) -> RunOptions {
    RunOptions {
        setup: setup(&reference()),
        out: out.to_path_buf(),
        force: false,
        scheme: None,
        initial_inputs: Default::default(),
        stop: None,
        signals: Default::default(),
    }
}

const PARAMS: [&str; 3] = ["cpg.ankle.w_m", "cpg.knee.w_m", "cpg.hip1.pf.theta"];

#[test]
fn a_short_search_is_reproducible_resumable_and_writes_a_set_gait_run_accepts() {
    let names: Vec<String> = PARAMS.iter().map(|s| s.to_string()).collect();
    let p = short_problem(Some(names), &[]).unwrap();
    assert_eq!(p.dims.len(), 3);
    let dir = tempfile::tempdir().unwrap();
    let a = search(&p, &opts(&dir.path().join("a"), 2, false), |_, _| ()).unwrap();
    // the search beats where it started
    let mut systems = vec![orchestrator::optimize::load_system(&p).unwrap()];
    let start = orchestrator::optimize::evaluate_all(&p, &mut systems, &[orchestrator::optimize::unit_start(&p.dims)]);
    let start = start[0].as_ref().unwrap().score;
    let best = a.best.as_ref().unwrap().1.score;
    assert!(best > start, "best {best} vs start {start}");
    let b = search(&p, &opts(&dir.path().join("b"), 2, false), |_, _| ()).unwrap();
    assert_eq!(a.es, b.es, "same seed, same search");
    // one generation, then resume for the second
    search(&p, &opts(&dir.path().join("c"), 1, false), |_, _| ()).unwrap();
    let c = search(&p, &opts(&dir.path().join("c"), 2, true), |_, _| ()).unwrap();
    assert_eq!(c.es, a.es, "resumed = uninterrupted");
    assert_eq!(a.history.len(), 2);
    // the best set runs in gait run
    let best = dir.path().join("a/best.ssv");
    assert!(best.exists());
    let mut sc = Scenario::parse("name = 'check'\nduration = 0.2", dir.path()).unwrap();
    sc.parameters.insert("cpg".into(), best);
    let ro = run_options(&dir.path().join("run"));
    assert!(run(&sc, &ro, |_, _| ()).unwrap().completed);
    // an existing search is not silently restarted
    let e = search(&p, &opts(&dir.path().join("a"), 2, false), |_, _| ()).unwrap_err();
    assert!(e.contains("--resume"), "{e}");
    // nor resumed under another objective
    let mut q = short_problem(Some(PARAMS.iter().map(|s| s.to_string()).collect()), &[]).unwrap();
    q.objective = orchestrator::scores::Objective::Similarity;
    let e = search(&q, &opts(&dir.path().join("a"), 3, true), |_, _| ()).unwrap_err();
    assert!(e.contains("objective: Score in the checkpoint, Similarity now"), "{e}");
}

#[test]
fn an_episode_scores_what_gait_run_reports_for_the_same_parameters() {
    // the committed normal gait, shortened to 2.6 s (scored from a third of it on)
    let mut sc = Scenario::read(&root().join("scenarios/normal.toml")).unwrap();
    sc.duration = 2.6;
    let p = problem_for(sc.clone(), Some(vec!["cpg.knee.w_m".into()]), &[]).unwrap();
    let mut systems = vec![orchestrator::optimize::load_system(&p).unwrap()];
    let ev = orchestrator::optimize::evaluate_all(&p, &mut systems, &[orchestrator::optimize::unit_start(&p.dims)]);
    let ev = ev[0].as_ref().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let ro = run_options(&dir.path().join("run"));
    let summary = run(&sc, &ro, |_, _| ()).unwrap();
    let m = summary.metrics.expect("metrics of the run");
    assert!(!m.fell, "the committed gait does not fall by 2.6 s");
    // the episode ran a second longer, but scores the same window
    assert_eq!(ev.mean_forward_speed, m.mean_forward_speed);
    assert_eq!(ev.score, m.score.total, "{ev:?} against {:?}", m.score);
}

#[test]
fn extra_starts_score_the_mean_of_each_starts_own_episode() {
    let mut sc = Scenario::read(&root().join("scenarios/normal.toml")).unwrap();
    sc.duration = 2.6;
    let other = root().join("params/body/mid-stride-40-90.ssv");
    let knee = Some(vec!["cpg.knee.w_m".to_string()]);
    let score_of = |p: &Problem| {
        let mut systems = vec![orchestrator::optimize::load_system(p).unwrap()];
        let x = orchestrator::optimize::unit_start(&p.dims);
        orchestrator::optimize::evaluate_all(p, &mut systems, &[x])
            .remove(0)
            .unwrap()
    };
    let own = score_of(&problem_for(sc.clone(), knee.clone(), &[]).unwrap());
    let mut from_other = sc.clone();
    from_other.parameters.insert("body".into(), other.clone());
    let alone = score_of(&problem_for(from_other, knee.clone(), &[]).unwrap());
    let both = score_of(
        &problem_for_also(
            sc.clone(),
            knee.clone(),
            &[],
            &[Also::Start {
                component: "body".into(),
                file: other.clone(),
            }],
        )
        .unwrap(),
    );
    assert_eq!(both.start_scores, vec![own.score, alone.score]);
    assert_ne!(own.score, alone.score, "the starts differ");
    assert_eq!(both.score, 0.5 * (own.score + alone.score));
    // the geometric mean of the same episodes (a zero floored at 1e-9)
    use orchestrator::optimize::Combine;
    let geometric = Combine::Geometric.of(&both.start_scores);
    assert!((geometric - (own.score.max(1e-9) * alone.score.max(1e-9)).sqrt()).abs() < 1e-12 * geometric.max(1e-9));
    assert!(geometric <= both.score, "no more than the mean");
    assert_eq!(
        Combine::Geometric.of(&[0.8, 0.0]),
        (0.8f64.ln() / 2.0 + 1e-9f64.ln() / 2.0).exp()
    );
    // the first episode first: the others add at most as much again, and only through it
    assert_eq!(
        Combine::Primary.of(&both.start_scores),
        own.score * 0.5 * (1.0 + alone.score)
    );
    assert_eq!(Combine::Primary.of(&[0.8]), 0.8);
    assert!(Combine::Primary.of(&[1.0, 1e-4]) > Combine::Primary.of(&[0.02, 1.0]));
    use clap::ValueEnum;
    assert_eq!(Combine::from_str("geometric", false), Ok(Combine::Geometric));
    assert_eq!(Combine::from_str("primary", false), Ok(Combine::Primary));
    assert!(Combine::from_str("product", false).is_err());
    // the other metrics are the scenario's own start's
    assert_eq!(both.mean_forward_speed, own.mean_forward_speed);
    // the same start written as a scenario of its own scores the same episode
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("other.toml");
    let text = format!(
        "name = 'other'\nduration = 2.6\n[parameters]\ncpg = '{}'\nbody = '{}'\n[set]\n'body.harness.drop' = 0.1\n",
        sc.parameters["cpg"].display(),
        other.display()
    );
    std::fs::write(&file, text).unwrap();
    assert_eq!(
        sc.set.get("body.harness.drop"),
        Some(&orchestrator::values::Written::Number(0.1)),
        "the scenario's settings, copied"
    );
    let with_scenario =
        score_of(&problem_for_also(sc.clone(), knee.clone(), &[], &[Also::Scenario(file.clone())]).unwrap());
    assert_eq!(with_scenario.start_scores, vec![own.score, alone.score]);
    let e = problem_for_also(
        sc.clone(),
        knee.clone(),
        &[],
        &[Also::Scenario(dir.path().join("nope.toml"))],
    )
    .err()
    .unwrap();
    assert!(e.contains("--also-scenario") && e.contains("nope.toml"), "{e}");
    let e = problem_for_also(
        sc.clone(),
        knee.clone(),
        &[],
        &[Also::Start {
            component: "integrator".into(),
            file: other.clone(),
        }],
    )
    .err()
    .unwrap();
    assert!(e.contains("integrator") && e.contains("no parameter set"), "{e}");
    // --start replaces the set in the scenario and in every extra scenario: both episodes then
    // run from the other posture, and each scores what that start alone scores
    let from =
        |sets: &[(String, PathBuf)]| problem_from(sc.clone(), knee.clone(), &[], &[Also::Scenario(file.clone())], sets);
    let started = from(&[("body".into(), other.clone())]).unwrap();
    assert_eq!(started.start_sets, vec![format!("body={}", other.display())]);
    assert_eq!(score_of(&started).start_scores, vec![alone.score, alone.score]);
    let e = from(&[("integrator".into(), other.clone())]).err().unwrap();
    assert!(
        e.contains("--start integrator=") && e.contains("no parameter set"),
        "{e}"
    );
}

#[test]
fn a_searched_body_parameter_lands_in_its_own_set() {
    let names = vec!["cpg.knee.w_m".to_string(), "body.muscles.passive_scale".to_string()];
    let p = short_problem(Some(names), &[]).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let ck = search(&p, &opts(dir.path(), 1, false), |_, _| ()).unwrap();
    let x = &ck.best.as_ref().unwrap().0;
    let read = |f: &str| std::fs::read_to_string(dir.path().join(f)).unwrap();
    let (cpg, body) = (read("best.ssv"), read("best-body.ssv"));
    assert!(cpg.contains("\"knee.w_m\"") && !cpg.contains("passive_scale"), "{cpg}");
    assert!(
        body.contains("\"muscles.passive_scale\"") && !body.contains("w_m"),
        "{body}"
    );
    let set = best_parameter_set(&p, x, "body", "b");
    assert_eq!(set.values.len(), 1);
    assert_eq!(set.values[0].1, p.values(x)[1]);
}

#[test]
fn the_start_competes_so_a_search_never_returns_worse() {
    let p = short_problem(Some(vec!["cpg.knee.w_m".into()]), &[]).unwrap();
    let dir = tempfile::tempdir().unwrap();
    // no generation at all: the best is the start, and its set is written
    let ck = search(&p, &opts(dir.path(), 0, false), |_, _| ()).unwrap();
    let (x, ev) = ck.best.unwrap();
    assert_eq!(x, orchestrator::optimize::unit_start(&p.dims));
    assert!(ev.score > 0.0);
    assert!(dir.path().join("best.ssv").exists());
}

#[test]
fn bad_search_input_is_named() {
    let e = short_problem(Some(vec!["cpg.hip1.nonsense".into()]), &[])
        .err()
        .unwrap();
    assert!(e.contains("hip1.nonsense"), "{e}");
    let e = short_problem(Some(vec!["cpg.knee.w_m".into()]), &[("cpg.knee.w_m".into(), 0.8, 0.2)])
        .err()
        .unwrap();
    assert!(e.contains("cpg.knee.w_m") && e.contains("min < max"), "{e}");
    let e = short_problem(Some(vec!["cpg.r.heel.force".into()]), &[]).err().unwrap();
    assert!(e.contains("not a parameter"), "{e}");
    let sc = Scenario::parse("name = 's'\nduration = 1.0", Path::new(".")).unwrap();
    let e = problem(ProblemSpec::of(sc), &setup(Path::new("/nope/ref.csv")))
        .err()
        .unwrap();
    assert!(e.contains("/nope/ref.csv"), "{e}");
    // an unwritable checkpoint: its folder is a file
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("file");
    std::fs::write(&file, "x").unwrap();
    let p = short_problem(Some(vec!["cpg.knee.w_m".into()]), &[]).unwrap();
    let e = search(&p, &opts(&file.join("sub"), 1, false), |_, _| ()).unwrap_err();
    assert!(e.contains("cannot create") && e.contains("file/sub"), "{e}");
}

#[test]
fn the_default_search_space_is_the_46_cpg_parameters() {
    let p = short_problem(None, &[]).unwrap();
    assert_eq!(p.dims.len(), 46);
    assert!(p.dims.iter().all(|d| d.lo < d.hi && (d.lo..=d.hi).contains(&d.start)));
}

#[test]
fn the_best_set_holds_each_name_once_with_the_value_that_was_evaluated() {
    let mut p = short_problem(Some(vec!["cpg.knee.w_m".into()]), &[]).unwrap();
    // as a scenario with a parameter set and a `[set]` entry for the same names
    let cpg = p.components.iter().position(|c| c == "cpg").unwrap();
    p.base.push((cpg, "knee.w_m".into(), 0.05));
    p.base.push((cpg, "hip1.w_m".into(), 0.25));
    let set = best_parameter_set(&p, &[0.5], "cpg", "best");
    let of = |n: &str| {
        set.values
            .iter()
            .filter(|(k, _)| k == n)
            .map(|(_, v)| *v)
            .collect::<Vec<_>>()
    };
    let d = &p.dims[0];
    assert_eq!(of("knee.w_m"), vec![d.lo + 0.5 * (d.hi - d.lo)]);
    assert_eq!(of("hip1.w_m"), vec![0.25]);
}

#[test]
fn parameter_files_expand_in_place() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.txt");
    std::fs::write(
        &f,
        "# reflexes\ncpg.reflex.sol_force\n\ncpg.reflex.vas_force  # vasti\n",
    )
    .unwrap();
    let names = vec!["cpg.knee.w_m".to_string(), format!("@{}", f.display())];
    assert_eq!(
        expand_parameter_files(&names).unwrap(),
        ["cpg.knee.w_m", "cpg.reflex.sol_force", "cpg.reflex.vas_force"]
    );
    let e = expand_parameter_files(&["@/nope/p.txt".to_string()]).unwrap_err();
    assert!(e.contains("/nope/p.txt"), "{e}");
}

#[test]
fn a_perturbed_episode_is_the_scenario_with_every_value_moved_by_its_share() {
    let mut sc = Scenario::read(&root().join("scenarios/normal.toml")).unwrap();
    // long enough for S_kin: in 2.6 s (3.6 s episodes) S_kin is 0 and both runs score the same gates
    sc.duration = 4.0;
    // bounds 0:1, so that a value is its point of the unit cube exactly
    let names = vec!["cpg.ankle.w_m".to_string(), "cpg.reflex.vas_swing".to_string()];
    let bounds = [
        ("cpg.ankle.w_m".to_string(), 0.0, 1.0),
        ("cpg.reflex.vas_swing".to_string(), 0.0, 1.0),
    ];
    // the scenario with the 0-th 5 % draw on `of` (the scenario itself without)
    let perturbing = |of: Option<PathBuf>| {
        problem_for_also(
            sc.clone(),
            Some(names.clone()),
            &bounds,
            &[Also::Perturbed {
                index: 0,
                size: 0.05,
                of,
            }],
        )
        .unwrap()
    };
    let p = perturbing(None);
    let x = orchestrator::optimize::unit_start(&p.dims);
    let v = p.values(&x);
    let moved = p.perturbed(&v, 0, 0.05);
    let signs = orchestrator::optimize::perturbation_signs(0, 2);
    for k in 0..2 {
        assert_eq!(moved[k], v[k] * (1.0 + signs[k] * 0.05));
    }
    // the draws are fixed, and differ between indices
    assert_eq!(signs, orchestrator::optimize::perturbation_signs(0, 2));
    let many = |i| orchestrator::optimize::perturbation_signs(i, 32);
    assert_ne!(many(0), many(1));
    assert!(many(0).iter().any(|s| *s > 0.0) && many(0).iter().any(|s| *s < 0.0));
    let eval = |p: &Problem, x: &[f64]| {
        let mut systems = vec![orchestrator::optimize::load_system(p).unwrap()];
        orchestrator::optimize::evaluate_all(p, &mut systems, &[x.to_vec()])
            .remove(0)
            .unwrap()
    };
    let both = eval(&p, &x);
    // the perturbed episode scores what the scenario scores at the moved values
    let alone = problem_for(sc.clone(), Some(names.clone()), &bounds).unwrap();
    let at_moved = eval(&alone, &moved);
    assert_eq!(both.start_scores, vec![eval(&alone, &x).score, at_moved.score]);
    assert_ne!(
        both.start_scores[0], both.start_scores[1],
        "5 % moves the gait: {:?}",
        both.start_scores
    );
    // the same draw on another scenario: that scenario at the moved values
    let normal = root().join("scenarios/normal.toml");
    let q = perturbing(Some(normal.clone()));
    let whole = problem_for(Scenario::read(&normal).unwrap(), Some(names.clone()), &bounds).unwrap();
    assert_eq!(eval(&q, &x).start_scores[1], eval(&whole, &moved).score);
    for bad in [0.0, 1.0, f64::NAN] {
        let e = short_problem_also(&[Also::Perturbed {
            index: 0,
            size: bad,
            of: None,
        }])
        .err()
        .unwrap();
        assert!(e.contains("--also-perturbed") && e.contains("(0, 1)"), "{e}");
    }
}

#[test]
fn a_pushed_episode_is_the_scenario_pushed_as_the_robustness_report_pushes() {
    let mut sc = Scenario::read(&root().join("scenarios/normal.toml")).unwrap();
    sc.duration = 4.0;
    let names = Some(vec!["cpg.ankle.w_m".to_string()]);
    let push = Also::Pushed { force: -300.0, at: 3.0 };
    let p = problem_for_also(sc.clone(), names.clone(), &[], std::slice::from_ref(&push)).unwrap();
    assert_eq!(push.to_string(), "pushed:-300@3");
    let x = orchestrator::optimize::unit_start(&p.dims);
    let eval = |p: &Problem| {
        let mut systems = vec![orchestrator::optimize::load_system(p).unwrap()];
        orchestrator::optimize::evaluate_all(p, &mut systems, std::slice::from_ref(&x))
            .remove(0)
            .unwrap()
    };
    let both = eval(&p);
    // the pushed episode scores what the robustness report's pushed scenario scores
    let pushed = orchestrator::robustness::pushed(sc.clone(), -300.0, 3.0);
    let alone = |sc: Scenario| eval(&problem_for(sc, names.clone(), &[]).unwrap()).score;
    assert_eq!(both.start_scores, vec![alone(sc.clone()), alone(pushed)]);
    // a hard shove backwards costs the gait
    assert!(both.start_scores[1] < both.start_scores[0], "{:?}", both.start_scores);
    for bad in [
        Also::Pushed { force: 60.0, at: 9.0 },
        Also::Pushed {
            force: f64::NAN,
            at: 3.0,
        },
    ] {
        let e = problem_for_also(sc.clone(), names.clone(), &[], &[bad]).err().unwrap();
        assert!(e.contains("--also-pushed") && e.contains("[0, 4)"), "{e}");
    }
}

fn short_problem_also(also: &[Also]) -> Result<Problem, String> {
    problem_for_also(short_scenario(), Some(vec!["cpg.knee.w_m".into()]), &[], also)
}

/// Every recipe in `folder` builds its search: real scenarios and sets, each searched name a
/// parameter, each start within its bounds. The recipes, for the caller's own checks.
fn recipes_that_build(folder: &str) -> Vec<(PathBuf, orchestrator::optimize::recipe::Recipe)> {
    use orchestrator::optimize::recipe::Recipe;
    let mut out = Vec::new();
    for entry in std::fs::read_dir(root().join(folder)).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let recipe = Recipe::read(&path).unwrap_or_else(|e| panic!("{e}"));
        let p =
            problem(recipe.spec().unwrap(), &setup(&reference())).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(
            p.dims.len(),
            recipe.parameters.as_ref().map_or(46, |n| n.len()),
            "{}",
            path.display()
        );
        assert!(
            p.dims.iter().all(|d| (d.lo..=d.hi).contains(&d.start)),
            "{}",
            path.display()
        );
        out.push((path, recipe));
    }
    out
}

#[test]
fn the_committed_recipes_name_real_files_and_parameters_within_bounds() {
    let recipes = recipes_that_build("recipes");
    for (path, recipe) in &recipes {
        let produced = recipe
            .produces
            .as_ref()
            .expect("a committed recipe names the set it produced");
        assert!(
            produced.is_file(),
            "{}: {} is missing",
            path.display(),
            produced.display()
        );
    }
    assert!(recipes.len() >= 3, "{} recipes", recipes.len());
}

#[test]
fn the_attempted_recipes_still_define_their_searches() {
    // recipes/attempts/ produced no set; each must still name real scenarios, parameters and
    // bounds, so that it reruns as its page in docs/ says
    let recipes = recipes_that_build("recipes/attempts");
    assert!(recipes.len() >= 7, "{} attempted recipes", recipes.len());
}

#[test]
fn the_best_set_leaves_out_the_inputs_a_scenario_starts() {
    // a speed scenario gives the requested speed, an input of cpg.fmu, in its `[set]`: the
    // searched set holds parameters only, so that it serves any request
    let sc = Scenario::parse(
        "name = 'short'\nduration = 1.0\n[parameters]\ncpg = '../params/cpg/default.ssv'\n[set]\n'cpg.mlr.speed' = 1.3\n'cpg.hip1.w_m' = 0.25",
        &root().join("scenarios"),
    )
    .unwrap();
    let p = problem_for(sc, Some(vec!["cpg.knee.w_m".into()]), &[]).unwrap();
    let set = best_parameter_set(&p, &[0.5], "cpg", "best");
    let names: Vec<&str> = set.values.iter().map(|(n, _)| n.as_str()).collect();
    assert!(!names.contains(&"mlr.speed"), "{names:?}");
    assert!(names.contains(&"hip1.w_m") && names.contains(&"knee.w_m"));
}
