//! `gait`: run the seed's experiments on the co-simulation and pack the system for other tools.

use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use orchestrator::install::Setup;
use orchestrator::master::InitialInputs;
use orchestrator::optimize::expand_parameter_files;
use orchestrator::optimize::recipe::{is_recipe, OtherStart, Recipe};
use orchestrator::run::{run, RunOptions};
use orchestrator::scenario::{Scenario, Scheme};
use orchestrator::signal_writer::SignalFormat;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "gait",
    about = "Neuromechanical gait co-simulation (cpg.fmu + body.fmu, FMI 2.0)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum SchemeArg {
    GaussSeidel,
    Jacobi,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (a name from scenarios/ or a .toml file) into an output folder
    Run(RunArgs),
    /// Search CPG (or any) parameters with CMA-ES for the best gated gait score: a recipe
    /// (recipes/), or a scenario and the flags that make one
    Optimize(OptimizeArgs),
    /// Run a scenario again under value draws, pushes, ground steps and body scales, and
    /// write a table of what walked (robustness.csv, robustness.md)
    Robustness(RobustnessArgs),
    /// Evaluate search candidates of a recipe, one JSON array of unit-cube values per line on
    /// standard input, one JSON result per line on standard output (what an executor's tasks
    /// run, e.g. on Ray)
    Evaluate {
        /// the search recipe
        recipe: PathBuf,
        #[command(flatten)]
        setup: Setup,
    },
    /// Plot two runs against each other (e.g. normal against freezing)
    Compare {
        a: PathBuf,
        b: PathBuf,
        #[arg(long, default_value = "out/normal_vs_freezing.png")]
        out: PathBuf,
    },
    /// Redraw the plots of a run folder
    Plot {
        folder: PathBuf,
        /// the human reference kinematics (default: the installation's)
        #[arg(long)]
        reference: Option<PathBuf>,
    },
    /// Pack the system and its FMUs into an .ssp that fmpy.ssp.simulate_ssp and other SSP
    /// tools run; with a scenario, its parameter sets, values and schedules too
    Pack {
        /// a scenario (a name from scenarios/ or a .toml file) to pack with the system
        scenario: Option<String>,
        /// the archive (default target/gait.ssp, or out/SCENARIO.ssp for a scenario)
        #[arg(long)]
        out: Option<PathBuf>,
        /// replace an existing archive
        #[arg(long)]
        force: bool,
        /// also list this output as a connector, so that tools recording connectors record it
        /// (`component.variable`, repeatable; with a scenario)
        #[arg(long)]
        record: Vec<String>,
        /// the system structure (default: the installation's)
        #[arg(long)]
        system: Option<PathBuf>,
        /// where the FMUs are (default: the installation's)
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
    },
}

#[derive(clap::Args)]
struct RobustnessArgs {
    /// a name from scenarios/ or a .toml file
    scenario: String,
    /// output folder (default out/robustness/SCENARIO)
    #[arg(long)]
    out: Option<PathBuf>,
    /// replace an existing report
    #[arg(long)]
    force: bool,
    /// value draws per size
    #[arg(long, default_value_t = 30)]
    draws: usize,
    /// shares by which every CPG value moves (uniform in ±size), comma-separated
    #[arg(long, value_delimiter = ',', default_values_t = vec![0.01, 0.02, 0.05])]
    sizes: Vec<f64>,
    /// push force at the pelvis (N, held 0.2 s)
    #[arg(long, default_value_t = 60.0)]
    push: f64,
    /// ground step height (m)
    #[arg(long, default_value_t = 0.02)]
    step: f64,
    /// also the 16 harness settings a freeze must restart in (drop 1, 1.5, 2.5, 5 cm × 40 000,
    /// 80 000 N/m × trolley brake 0, 0.2); such a trial walked if it also walked ≥ 0.8 m/s
    /// over its last 3 s
    #[arg(long)]
    harness: bool,
    /// how long each trial runs (s; default: the scenario's duration)
    #[arg(long)]
    seconds: Option<f64>,
    /// parallel workers (default: the cores; the results do not depend on it)
    #[arg(long)]
    workers: Option<usize>,
    #[command(flatten)]
    setup: Setup,
    /// use this parameter set for a component instead of the scenario's, `component=file.ssv`
    #[arg(long = "params", value_name = "PARAMETER_SETS")]
    parameter_sets: Vec<String>,
}

fn robustness_command(args: RobustnessArgs) -> Result<(), String> {
    use orchestrator::robustness::{report, write, RobustnessOptions};
    let mut sc = Scenario::read(&scenario_path(&args.scenario))?;
    sc.override_with(&args.parameter_sets, &[])?;
    if let Some(seconds) = args.seconds {
        if !(seconds.is_finite() && seconds > sc.scoring_window_start() - sc.start) {
            return Err(format!(
                "--seconds {seconds}: expected a duration past the scoring window's start ({} s)",
                sc.scoring_window_start() - sc.start
            ));
        }
        sc.duration = (seconds / sc.step).round() * sc.step;
    }
    let out = args.out.unwrap_or_else(|| Path::new("out/robustness").join(&sc.name));
    orchestrator::robustness::refuse_existing(&out, args.force)?;
    let opts = RobustnessOptions {
        setup: args.setup,
        draws: args.draws,
        sizes: args.sizes,
        push: args.push,
        step: args.step,
        harness: args.harness,
        workers: args
            .workers
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
    };
    let results = report(&sc, &opts, |n, total, r| {
        eprintln!(
            "[{n}/{total}] {} {}: {}",
            r.kind,
            r.value,
            match (r.fell_at, &r.error) {
                (_, Some(e)) => format!("did not run: {e}"),
                (Some(t), None) => format!("fell at {t:.2} s"),
                (None, None) => format!(
                    "{}, {:.2} m/s ({:.2} over the last 3 s)",
                    if r.walked { "walked" } else { "no fall, did not walk" },
                    r.speed,
                    r.final_speed
                ),
            }
        )
    })?;
    let files = write(&out, &sc.name, &results, args.force)?;
    print!("{}", orchestrator::robustness::to_markdown(&sc.name, &results));
    for f in files {
        println!("  {}", f.display());
    }
    Ok(())
}

#[derive(clap::Args)]
struct RunArgs {
    scenario: String,
    /// output folder (default out/SCENARIO)
    #[arg(long)]
    out: Option<PathBuf>,
    /// replace an existing output folder
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    setup: Setup,
    /// override the scenario's coupling scheme
    #[arg(long, value_enum)]
    scheme: Option<SchemeArg>,
    /// start connected inputs at 0 (as fmpy's simulate_ssp) instead of the initial outputs
    #[arg(long)]
    zero_initial_inputs: bool,
    /// no progress bar
    #[arg(long)]
    quiet: bool,
    /// no plots
    #[arg(long)]
    no_plots: bool,
    /// how the signals are written: signals.csv (text) or signals.arrows (an Arrow IPC stream,
    /// for pyarrow, polars and pandas; smaller and quicker to write and read)
    #[arg(long, value_enum, default_value_t)]
    signals: SignalFormat,
    /// use this parameter set for a component instead of the scenario's, `component=file.ssv`
    #[arg(long = "params")]
    parameter_sets: Vec<String>,
    /// set one value on top of the scenario's, `component.variable=value` (repeatable; a
    /// number, or true/false)
    #[arg(long = "set")]
    values: Vec<String>,
}

#[derive(clap::Args)]
struct OptimizeArgs {
    /// a search recipe (a name from recipes/ or a .toml file), or the scenario episodes run
    /// (a name from scenarios/ or a .toml file; one second past its duration)
    target: String,
    /// parameters to search, `component.variable`, or `@file` with one name per line (`#`
    /// comments) (default: the 46 CPG parameters)
    #[arg(long, value_delimiter = ',')]
    params: Option<Vec<String>>,
    /// bounds overriding the model description's, `name=lo:hi` (repeatable)
    #[arg(long = "bound")]
    bounds: Vec<String>,
    /// also score each candidate from another start: the scenario with this component's
    /// parameter set replaced, `component=file.ssv` (repeatable; the score is the mean over
    /// the scenario's own start and these)
    #[arg(long = "also-start")]
    also_start: Vec<String>,
    /// also score each candidate in another scenario (a name from scenarios/ or a .toml file;
    /// repeatable; its episode's score joins the mean)
    #[arg(long = "also-scenario")]
    also_scenario: Vec<String>,
    /// also score each candidate's episodes (the scenario's and each --also-scenario's) with
    /// every searched value v moved to v·(1 ± SIZE), the signs a fixed random draw
    /// (repeatable: the k-th gets the k-th draw)
    #[arg(long = "also-perturbed", value_name = "SIZE")]
    also_perturbed: Vec<f64>,
    /// also score each candidate in the scenario with a push at the pelvis, FORCE N (negative:
    /// backward) from TIME s for 0.2 s, `FORCE@TIME` (repeatable; as `gait robustness` pushes)
    #[arg(long = "also-pushed", value_name = "FORCE@TIME")]
    also_pushed: Vec<String>,
    /// start from this parameter set instead of the scenarios' own, in every episode (the
    /// scenario's, its --also-scenario ones'), `component=file.ssv` (repeatable)
    #[arg(long = "start")]
    start: Vec<String>,
    /// what the search maximizes [default: score]
    #[arg(long, value_enum)]
    objective: Option<orchestrator::scores::Objective>,
    /// how the episodes' scores make one: `mean`, or `geometric` (a relative gain counts the
    /// same in every episode) [default: mean]
    #[arg(long, value_enum)]
    combine: Option<orchestrator::optimize::Combine>,
    /// generations (overrides a recipe's) [default: 20]
    #[arg(long)]
    generations: Option<u64>,
    /// population λ (overrides a recipe's; default 4 + ⌊3 ln n⌋)
    #[arg(long)]
    population: Option<usize>,
    /// initial step size in the unit cube of the bounds (overrides a recipe's) [default: 0.2]
    #[arg(long)]
    sigma: Option<f64>,
    /// the random seed (overrides a recipe's) [default: 1]
    #[arg(long)]
    seed: Option<u64>,
    /// parallel workers (default: the cores; the results do not depend on it)
    #[arg(long)]
    workers: Option<usize>,
    /// output folder: checkpoint.json, best.ssv, history.csv, recipe.toml (default
    /// out/optimize/NAME)
    #[arg(long)]
    out: Option<PathBuf>,
    /// continue the search saved in OUT/checkpoint.json
    #[arg(long)]
    resume: bool,
    /// run each generation's episodes as tasks on this Ray cluster (`auto`: the running one;
    /// else HOST:PORT); the results are the local run's
    #[arg(long, value_name = "ADDRESS")]
    ray: Option<String>,
    #[command(flatten)]
    setup: Setup,
}

fn scenario_path(s: &str) -> PathBuf {
    named_file(s, "scenarios")
}

/// A file given by path, or by a bare name in `folder` (`NAME.toml`: the working directory's,
/// else the installation's).
fn named_file(s: &str, folder: &str) -> PathBuf {
    orchestrator::install::named(s, folder)
}

/// What `gait optimize TARGET` names: a recipe file, or a scenario (a bare name is looked up in
/// scenarios/, then recipes/).
fn optimize_target(target: &str) -> PathBuf {
    let scenario = scenario_path(target);
    let recipe = named_file(target, "recipes");
    if !scenario.exists() && recipe.exists() {
        recipe
    } else {
        scenario
    }
}

fn parse_bound(b: &str) -> Result<(String, f64, f64), String> {
    let bad = || format!("bound {b:?}: expected name=lo:hi");
    let (name, range) = b.split_once('=').ok_or_else(bad)?;
    let (lo, hi) = range.split_once(':').ok_or_else(bad)?;
    let lo: f64 = lo.trim().parse().map_err(|_| bad())?;
    let hi: f64 = hi.trim().parse().map_err(|_| bad())?;
    if lo >= hi || lo.is_nan() || hi.is_nan() {
        return Err(format!("bound {name}: min {lo} is not below max {hi}"));
    }
    Ok((name.trim().to_string(), lo, hi))
}

fn optimize(
    recipe: &Recipe,
    setup: &Setup,
    opts: orchestrator::optimize::SearchOptions,
    ray: Option<&str>,
) -> Result<(), String> {
    use orchestrator::optimize::{problem, search::search_on, Executor};
    let problem = problem(recipe.spec()?, setup)?;
    let workers = opts.workers;
    let executor = |p: &orchestrator::optimize::Problem| match ray {
        Some(address) => Ok(Executor::Ray(orchestrator::optimize::ray::Ray::start(
            address, recipe, setup,
        )?)),
        None => Executor::local(p, workers),
    };
    let lambda = opts
        .population
        .unwrap_or_else(|| orchestrator::cmaes::default_population(problem.dims.len()));
    let bar = ProgressBar::new(opts.generations * lambda as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg}\n[{bar:40}] {pos}/{len} evaluations, {elapsed}, ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    // without a terminal (a log file, CI) the bar is hidden: one line per generation instead
    let log_lines = !std::io::IsTerminal::is_terminal(&std::io::stderr());
    let start = std::time::Instant::now();
    let mut evaluations = 0u64;
    let ck = search_on(&problem, &opts, executor, |ck, results| {
        if let Some((_, ev)) = &ck.best {
            // the generation's own best and the step size show whether the population is near the
            // best or, as around a fragile gait, falling everywhere while the best stands still
            let this_generation = ck.history.last().map_or(f64::NAN, |h| h.1);
            let message = format!(
                "generation {}: best score {:.4} (S_kin {:.3} · survive {:.3} · speed {:.3} · steps {:.3} · slip {:.3} · limits {:.3}; {:.2} m/s, {:.2} s simulated); this generation {:.4}, σ {:.3}",
                ck.es.generation,
                ev.score,
                ev.similarity,
                ev.survive,
                ev.speed,
                ev.steps,
                ev.slip,
                ev.limits,
                ev.mean_forward_speed,
                ev.simulated,
                this_generation,
                ck.es.sigma
            );
            let message = if ev.start_scores.len() > 1 {
                let each: Vec<String> = ev.start_scores.iter().map(|s| format!("{s:.3}")).collect();
                format!("{message}; by start {}", each.join(" / "))
            } else {
                message
            };
            if log_lines {
                println!("{message} [{:.0} s]", start.elapsed().as_secs_f64());
            }
            bar.set_message(message);
        }
        let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
        if let Some(e) = failures.first() {
            // standard error whether or not a bar is shown (a hidden bar's println is lost)
            let warning = format!(
                "generation {}: {} evaluation(s) failed, e.g.: {e}",
                ck.es.generation,
                failures.len()
            );
            bar.suspend(|| eprintln!("gait optimize: {warning}"));
        }
        evaluations += results.len() as u64;
        bar.set_position(ck.es.generation * lambda as u64);
    })?;
    bar.finish();
    let hours = start.elapsed().as_secs_f64() / 3600.0;
    if evaluations > 0 {
        println!(
            "{evaluations} evaluations in {:.1} min ({:.0} per hour on {} workers)",
            hours * 60.0,
            evaluations as f64 / hours,
            opts.workers
        );
    }
    match &ck.best {
        Some((_, ev)) => println!(
            "best score {:.4}; parameters in {}",
            ev.score,
            opts.out.join("best.ssv").display()
        ),
        None => println!("no successful evaluation"),
    }
    // a recipe that says what it produced is checked against it once it ran its generations
    if let Some(produced) = recipe
        .produces
        .as_ref()
        .filter(|_| ck.es.generation == recipe.generations)
    {
        let best = std::fs::read(opts.out.join("best.ssv")).unwrap_or_default();
        match std::fs::read(produced) {
            Ok(committed) if committed == best => {
                println!("best.ssv reproduces {} byte for byte", produced.display())
            }
            Ok(_) => println!(
                "best.ssv differs from {}, which the recipe produced",
                produced.display()
            ),
            Err(e) => println!("cannot compare with {}: {e}", produced.display()),
        }
    }
    Ok(())
}

/// The recipe `gait optimize` flags describe (paths as given, relative to the working folder).
#[allow(clippy::too_many_arguments)]
fn recipe_of_flags(
    scenario: PathBuf,
    params: Option<Vec<String>>,
    bounds: &[String],
    also_start: &[String],
    also_scenario: &[String],
    perturbed: Vec<f64>,
    pushed: &[String],
    start: &[String],
    objective: Option<orchestrator::scores::Objective>,
    combine: Option<orchestrator::optimize::Combine>,
) -> Result<Recipe, String> {
    let pushes = pushed
        .iter()
        .map(|p| {
            let bad = || format!("--also-pushed {p:?}: expected FORCE@TIME, e.g. 60@4.5");
            let (force, at) = p.split_once('@').ok_or_else(bad)?;
            Ok([
                force.trim().parse().map_err(|_| bad())?,
                at.trim().parse().map_err(|_| bad())?,
            ])
        })
        .collect::<Result<Vec<[f64; 2]>, String>>()?;
    let component_file = |option: &str, s: &str| match s.split_once('=') {
        Some((c, f)) if !c.is_empty() && !f.is_empty() => Ok((c.to_string(), PathBuf::from(f))),
        _ => Err(format!("{option} {s:?}: expected component=file.ssv")),
    };
    let mut start_sets = std::collections::BTreeMap::new();
    for s in start {
        let (c, f) = component_file("--start", s)?;
        if start_sets.insert(c.clone(), f).is_some() {
            return Err(format!("--start {c}=… is given twice: say which set you mean"));
        }
    }
    let mut bound_table = std::collections::BTreeMap::new();
    for b in bounds {
        let (name, lo, hi) = parse_bound(b)?;
        if bound_table.insert(name.clone(), [lo, hi]).is_some() {
            return Err(format!("--bound {name} is given twice: say which bounds you mean"));
        }
    }
    let recipe = Recipe {
        description: String::new(),
        produces: None,
        scenario,
        also_scenarios: also_scenario.iter().map(|s| scenario_path(s)).collect(),
        also_starts: also_start
            .iter()
            .map(|s| component_file("--also-start", s).map(|(component, set)| OtherStart { component, set }))
            .collect::<Result<_, _>>()?,
        perturbed,
        pushes,
        start: start_sets,
        objective: objective.unwrap_or_default(),
        combine: combine.unwrap_or_default(),
        parameters: params.map(|p| expand_parameter_files(&p)).transpose()?,
        generations: 20,
        population: None,
        sigma: 0.2,
        seed: 1,
        bounds: bound_table,
    };
    recipe.check()?;
    Ok(recipe)
}

/// The freezing windows a run folder's summary records.
fn read_windows(folder: &Path) -> Result<Vec<(f64, f64)>, String> {
    let text = std::fs::read_to_string(folder.join("summary.json"))
        .map_err(|e| format!("{}: no summary.json ({e}): not a run folder", folder.display()))?;
    let summary: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("summary.json: {e}"))?;
    Ok(serde_json::from_value(summary["freeze_windows"].clone()).unwrap_or_default())
}

/// A flag that Ctrl-C, SIGTERM or SIGHUP sets, so that a run stops at its next step and writes
/// its summary and plots instead of vanishing.
fn stop_on_signal() -> Result<std::sync::Arc<std::sync::atomic::AtomicBool>, String> {
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let set = flag.clone();
    ctrlc::set_handler(move || set.store(true, std::sync::atomic::Ordering::Relaxed))
        .map_err(|e| format!("cannot watch for Ctrl-C: {e}"))?;
    Ok(flag)
}

fn run_command(args: RunArgs) -> Result<(), String> {
    let RunArgs {
        scenario,
        out,
        force,
        setup,
        scheme,
        zero_initial_inputs,
        quiet,
        no_plots,
        signals,
        parameter_sets,
        values,
    } = args;
    let mut sc = Scenario::read(&scenario_path(&scenario))?;
    sc.override_with(&parameter_sets, &values)?;
    let out = out.unwrap_or_else(|| Path::new("out").join(&sc.name));
    let opts = RunOptions {
        setup: setup.clone(),
        out: out.clone(),
        force,
        scheme: scheme.map(|s| match s {
            SchemeArg::GaussSeidel => Scheme::GaussSeidel,
            SchemeArg::Jacobi => Scheme::Jacobi,
        }),
        initial_inputs: if zero_initial_inputs {
            InitialInputs::Zero
        } else {
            InitialInputs::FromOutputs
        },
        stop: Some(stop_on_signal()?),
        signals,
    };
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(sc.steps() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} steps, {elapsed} elapsed, ETA {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message(format!("{} ({} s)", sc.name, sc.duration));
    let summary = run(&sc, &opts, |k, _| {
        if k % 50 == 0 {
            bar.set_position(k)
        }
    })?;
    bar.finish_and_clear();
    let rtf = (summary.simulated_until - summary.start) / summary.wall_seconds;
    if summary.error.is_none() {
        println!(
            "{}: {} s simulated in {:.1} s ({rtf:.2}× real time) → {}",
            sc.name,
            summary.duration,
            summary.wall_seconds,
            out.display()
        );
    }
    if let Some(m) = &summary.metrics {
        println!(
            "  score {:.3} (S_kin {:.3}), speed {:.3} m/s, heel strikes {} right / {} left, harness {:.0} % of body weight, joint-limit torque {:.0} N·m, {}{}",
            m.score.total,
            m.similarity,
            m.mean_forward_speed,
            m.heel_strikes_right,
            m.heel_strikes_left,
            100.0 * m.mean_harness_share_of_body_weight,
            m.mean_limit_torque,
            if m.fell { format!("fell at {:.2} s", m.time_survived) } else { "no fall".into() },
            match (m.metabolic_power, m.cost_of_transport, m.net_cost_of_transport) {
                (Some(p), Some(gross), Some(net)) => format!(
                    "\n  metabolic power {p:.0} W, cost of transport {gross:.2} J/kg/m gross, {net:.2} net"
                ),
                (Some(p), _, _) => format!("\n  metabolic power {p:.0} W"),
                _ => String::new(),
            }
        );
        let right: Vec<String> = m
            .joint_work
            .iter()
            .filter(|w| w.joint.ends_with("_r"))
            .map(|w| {
                format!(
                    "{} {:+.0}/{:+.0} J",
                    w.joint.trim_end_matches("_r"),
                    w.positive,
                    w.negative
                )
            })
            .collect();
        if !right.is_empty() {
            println!(
                "  muscle work per stride, right leg (positive/negative): {}",
                right.join(", ")
            );
        }
        if let Some(g) = &m.vertical_grf {
            println!(
                "  right foot's vertical ground force: peak {:.2} body weights; humps {:.2} and {:.2}, dip {:.2}",
                g.peak, g.first_hump, g.second_hump, g.mid_stance_dip
            );
        }
        if let Some(r) = m.grf_shape {
            println!("  its shape against Winter's: r = {r:.2}");
        }
        if !m.emg_groups.is_empty() {
            let groups: Vec<String> = m
                .emg_groups
                .iter()
                .map(|g| format!("{} {:.2}", g.group, g.balanced))
                .collect();
            println!(
                "  muscle timing against Perry (balanced; 0.5 = silent or always on): {:.2} — {}",
                m.emg_balanced_agreement,
                groups.join(", ")
            );
            let above: Vec<String> = m
                .emg_groups
                .iter()
                .map(|g| format!("{} {:.0} %", g.group, 100.0 * g.above_half))
                .collect();
            println!("  share of the cycle above 1/2 activation: {}", above.join(", "));
        }
    }
    for r in summary.metrics.iter().flat_map(|m| &m.speed_tracking) {
        println!(
            "  requested {:.2} m/s over [{}, {}) s: {}, {}",
            r.requested,
            r.from,
            r.to,
            r.reached
                .map_or("the run ended before it".into(), |v| format!("reached {v:.3} m/s")),
            r.time_to_reach.map_or(
                format!("not within ±{} m/s to its end", orchestrator::metrics::SPEED_BAND),
                |t| format!("within ±{} m/s from {t:.2} s on", orchestrator::metrics::SPEED_BAND)
            )
        );
    }
    for f in &summary.freezing {
        let cm = |x: Option<f64>| x.map_or("–".into(), |x| format!("{:.1}", 100.0 * x));
        println!(
            "  freeze [{}, {}) s: mean excitation {:.3}, {}; from {} s on the harness carries {} % of the body weight and the feet move {} cm, the higher heel {} cm up; {:.2} m/s over the last 3 s",
            f.window.0,
            f.window.1,
            f.mean_excitation_in_window,
            f.time_to_stop.map_or("never below 0.1 m/s".into(), |t| format!("below 0.1 m/s {t:.2} s after the command")),
            f.window.0 + orchestrator::metrics::STANDING_AFTER,
            cm(f.standing_harness_share),
            cm(f.standing_feet_motion),
            cm(f.standing_heel_lift),
            f.final_speed
        );
    }
    if !no_plots {
        // a failed or interrupted run is plotted up to where it got
        let reference = setup.reference_file().ok();
        match orchestrator::plots::plot_run(&out, reference.as_deref(), &summary.freeze_windows) {
            Ok(plots) => {
                orchestrator::run::note_written(&out, &plots)?;
                for p in plots {
                    println!("  {}", p.display());
                }
            }
            Err(e) if summary.error.is_some() => eprintln!("gait: no plots of the partial run: {e}"),
            Err(e) => return Err(e),
        }
    }
    match &summary.error {
        None => Ok(()),
        Some(e) => Err(format!(
            "{} {} {e}; results up to t = {} are in {}",
            sc.name,
            if summary.interrupted { "was" } else { "failed" },
            summary.simulated_until,
            out.display()
        )),
    }
}

fn optimize_command(args: OptimizeArgs) -> Result<(), String> {
    let OptimizeArgs {
        target,
        params,
        bounds,
        also_start,
        also_scenario,
        also_perturbed,
        also_pushed,
        start,
        objective,
        combine,
        generations,
        population,
        sigma,
        seed,
        workers,
        out,
        resume,
        ray,
        setup,
    } = args;
    let path = optimize_target(&target);
    let (mut recipe, name) = if is_recipe(&path) {
        // the recipe is the problem: flags that would change it are refused, not merged
        let given: Vec<&str> = [
            ("--params", params.is_some()),
            ("--bound", !bounds.is_empty()),
            ("--also-start", !also_start.is_empty()),
            ("--also-scenario", !also_scenario.is_empty()),
            ("--also-perturbed", !also_perturbed.is_empty()),
            ("--also-pushed", !also_pushed.is_empty()),
            ("--start", !start.is_empty()),
            ("--objective", objective.is_some()),
            ("--combine", combine.is_some()),
        ]
        .into_iter()
        .filter_map(|(flag, on)| on.then_some(flag))
        .collect();
        if !given.is_empty() {
            return Err(format!(
                "{}: a recipe defines the search problem, so {} cannot change it: edit a copy of the recipe",
                path.display(),
                given.join(", ")
            ));
        }
        let stem = path
            .file_stem()
            .map_or("recipe".into(), |s| s.to_string_lossy().into_owned());
        (Recipe::read(&path)?, stem)
    } else {
        let name = Scenario::read(&path)?.name;
        let recipe = recipe_of_flags(
            path,
            params,
            &bounds,
            &also_start,
            &also_scenario,
            also_perturbed,
            &also_pushed,
            &start,
            objective,
            combine,
        )?;
        (recipe, name)
    };
    recipe.generations = generations.unwrap_or(recipe.generations);
    recipe.population = population.or(recipe.population);
    recipe.sigma = sigma.unwrap_or(recipe.sigma);
    recipe.seed = seed.unwrap_or(recipe.seed);
    let out = out.unwrap_or_else(|| Path::new("out/optimize").join(&name));
    let workers = workers.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let opts = orchestrator::optimize::SearchOptions {
        generations: recipe.generations,
        population: recipe.population,
        sigma: recipe.sigma,
        seed: recipe.seed,
        workers,
        out,
        resume,
        recipe: Some(recipe.to_portable_toml()?),
    };
    optimize(&recipe, &setup, opts, ray.as_deref())
}

/// `gait evaluate`: candidates in, results out, a line each, in order.
fn evaluate_command(recipe: &Path, setup: &Setup) -> Result<(), String> {
    use std::io::{BufRead, Write};
    let recipe = Recipe::read(recipe)?;
    let problem = orchestrator::optimize::problem(recipe.spec()?, setup)?;
    let mut systems = vec![orchestrator::optimize::load_system(&problem)?];
    let stdout = std::io::stdout();
    for line in std::io::stdin().lock().lines() {
        let line = line.map_err(|e| format!("reading the candidates: {e}"))?;
        if line.trim().is_empty() {
            continue;
        }
        let x: Vec<f64> =
            serde_json::from_str(&line).map_err(|e| format!("a candidate is not a JSON array of numbers: {e}"))?;
        if x.len() != problem.dims.len() {
            return Err(format!(
                "a candidate has {} values, the recipe searches {}",
                x.len(),
                problem.dims.len()
            ));
        }
        let result = orchestrator::optimize::evaluate_all(&problem, &mut systems, std::slice::from_ref(&x))
            .pop()
            .expect("one result per candidate");
        let wire = orchestrator::optimize::ray::Wire::of(result);
        let mut out = stdout.lock();
        writeln!(out, "{}", serde_json::to_string(&wire).expect("a result serializes"))
            .and_then(|_| out.flush())
            .map_err(|e| format!("writing a result: {e}"))?;
    }
    Ok(())
}

fn main() -> ExitCode {
    match real_main() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gait: {e}");
            ExitCode::FAILURE
        }
    }
}

fn real_main() -> Result<(), String> {
    match Cli::parse().command {
        Command::Run(args) => run_command(args),
        Command::Robustness(args) => robustness_command(args),
        Command::Optimize(args) => optimize_command(args),
        Command::Evaluate { recipe, setup } => evaluate_command(&recipe, &setup),
        Command::Compare { a, b, out } => {
            let windows = read_windows(&b)?;
            println!("{}", orchestrator::plots::compare(&a, &b, &out, &windows)?.display());
            Ok(())
        }
        Command::Plot { folder, reference } => {
            let windows = read_windows(&folder)?;
            let reference = Setup {
                reference,
                ..Setup::default()
            }
            .reference_file()
            .ok();
            let plots = orchestrator::plots::plot_run(&folder, reference.as_deref(), &windows)?;
            if folder.join(orchestrator::run::RUN_MARKER).exists() {
                orchestrator::run::note_written(&folder, &plots)?;
            }
            for p in plots {
                println!("{}", p.display());
            }
            Ok(())
        }
        Command::Pack {
            scenario,
            out,
            force,
            record,
            system,
            fmu_dir,
        } => {
            let setup = Setup {
                system,
                fmu_dir,
                reference: None,
            };
            let out = match (&out, &scenario) {
                (Some(o), _) => o.clone(),
                (None, Some(s)) => Path::new("out").join(format!("{}.ssp", Scenario::read(&scenario_path(s))?.name)),
                (None, None) => PathBuf::from("target/gait.ssp"),
            };
            if out.exists() && !force {
                return Err(format!(
                    "{} exists: choose another --out or replace it (--force)",
                    out.display()
                ));
            }
            match scenario {
                Some(s) => {
                    let sc = Scenario::read(&scenario_path(&s))?;
                    orchestrator::ssp::pack_scenario(&sc, &setup, &record, &out)?
                }
                None if !record.is_empty() => return Err("--record needs a scenario to pack".into()),
                None => orchestrator::ssp::pack(&setup.system_file()?, &setup.fmus()?, &out)?,
            }
            println!("{}", out.display());
            Ok(())
        }
    }
}
