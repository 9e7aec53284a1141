#![allow(clippy::needless_range_loop)] // [side][cpg][half] loops read like the equations
//! Properties of the network that `shared/design/cpg.md` and the seed state, checked by
//! simulation.

use cpg_network::rhythm::{self, PairState};
use cpg_network::*;
use rand::{Rng, SeedableRng};

const DT: f64 = 0.001;

/// Upward crossings of `level` (linearly interpolated times).
fn crossings(series: &[f64], level: f64, dt: f64) -> Vec<f64> {
    series
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] < level && w[1] >= level)
        .map(|(i, w)| (i as f64 + (level - w[0]) / (w[1] - w[0])) * dt)
        .collect()
}

/// Mean frequency (Hz) from upward crossings, skipping the first.
fn frequency(series: &[f64], level: f64, dt: f64) -> f64 {
    let c = crossings(series, level, dt);
    assert!(c.len() >= 4, "too few oscillations: {} crossings", c.len());
    (c.len() - 2) as f64 / (c[c.len() - 1] - c[1])
}

/// Run the network for `duration`, recording `pick(outputs)` after each step.
fn record(
    net: &mut Network,
    duration: f64,
    mut inputs: impl FnMut(f64) -> Inputs,
    mut pick: impl FnMut(&Outputs) -> f64,
) -> Vec<f64> {
    let n = (duration / DT).round() as usize;
    let mut t = 0.0;
    (0..n)
        .map(|_| {
            net.step(&inputs(t), DT).unwrap();
            t += DT;
            pick(net.outputs())
        })
        .collect()
}

/// Every output over `steps` steps of a network built at `inputs(0)`, step k taking `inputs(k)`.
fn outputs_over(p: Params, steps: usize, inputs: impl Fn(usize) -> Inputs) -> Vec<Outputs> {
    let mut net = Network::new(p, &inputs(0)).unwrap();
    (0..steps)
        .map(|k| {
            net.step(&inputs(k), DT).unwrap();
            *net.outputs()
        })
        .collect()
}

fn params_with(f: impl FnOnce(&mut Params)) -> Params {
    let mut p = Params::default();
    f(&mut p);
    p
}

#[test]
fn rg_frequency_matches_closed_form_from_half_to_two_hertz() {
    for f in [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0] {
        let p = params_with(|p| p.rg.frequency = f);
        assert_eq!((p.rg.sigma_f, p.rg.tau_m, p.rg.tau_s), (1.5, 0.35, 3.5));
        let mut net = Network::new(p, &Inputs::default()).unwrap();
        let v = record(&mut net, 20.0, |_| Inputs::default(), |o| o.rg[RIGHT][HIP1][FLEX]);
        let measured = frequency(&v, 0.0, DT);
        assert!((measured / f - 1.0).abs() < 0.02, "f = {f}: measured {measured}");
        // a single cell (no inhibition) too
        let q = RgParams {
            w_inh: 0.0,
            frequency: f,
            ..RgParams::default()
        };
        let mut s = PairState::new([0.5, 0.0], [0.0; 2], q.sigma_s());
        let v: Vec<f64> = (0..30_000)
            .map(|_| {
                s = rhythm::rk4_step(&q, &s, 0.0, DT);
                s.v[0]
            })
            .collect();
        let single = frequency(&v[10_000..], 0.0, DT);
        assert!(
            (single / f - 1.0).abs() < 0.02,
            "single cell f = {f}: measured {single}"
        );
    }
}

#[test]
fn oscillating_or_damped_as_the_hopf_condition_says() {
    let (tau_m, tau_s) = (0.35, 3.5);
    let hopf = 1.0 + tau_m / tau_s;
    let mut checked = 0;
    for sigma_f in [0.8, 1.0, 1.04, 1.2, 1.5, 2.0, 3.0] {
        for sigma_s in [0.0, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 20.0, 50.0] {
            let p = RgParams {
                tau_m,
                tau_s,
                sigma_f,
                w_inh: 0.0,
                ..RgParams::default()
            };
            let threshold = if sigma_f > 1.0 {
                let z = sigma_f.sqrt().acosh();
                sigma_f * z.tanh() / z - 1.0
            } else {
                f64::NEG_INFINITY
            };
            // grid points on a boundary are ambiguous in finite time
            if (sigma_f - hopf).abs() < 0.05 || (sigma_s - threshold).abs() < 0.05 {
                continue;
            }
            let predicted = p.self_oscillating(sigma_s);
            let mut s = PairState::new([0.05, 0.05], [0.0; 2], sigma_s);
            let mut late = (f64::INFINITY, f64::NEG_INFINITY);
            for k in 0..150_000 {
                s = rhythm::rk4_step(&p, &s, 0.0, DT);
                if k >= 140_000 {
                    late = (late.0.min(s.v[0]), late.1.max(s.v[0]));
                }
            }
            let ptp = late.1 - late.0;
            let oscillating = ptp > 0.2;
            assert!(
                oscillating || ptp < 0.01,
                "σf {sigma_f} σs {sigma_s}: ambiguous amplitude {ptp}"
            );
            assert_eq!(oscillating, predicted, "σf {sigma_f} σs {sigma_s}: amplitude {ptp}");
            checked += 1;
        }
    }
    assert!(checked >= 40, "only {checked} grid points away from the boundaries");
}

#[test]
fn flexor_and_extensor_run_in_antiphase_from_random_starts() {
    let p = RgParams {
        w_inh: 0.3,
        ..RgParams::default()
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for trial in 0..10 {
        let mut s = PairState::new(
            [rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)],
            [rng.gen_range(-2.0..2.0), rng.gen_range(-2.0..2.0)],
            p.sigma_s(),
        );
        let mut f = Vec::new();
        let mut e = Vec::new();
        for k in 0..40_000 {
            s = rhythm::rk4_step(&p, &s, 0.0, DT);
            if k >= 30_000 {
                f.push(s.v[0]);
                e.push(s.v[1]);
            }
        }
        let r = pearson(&f, &e);
        assert!(r < -0.95, "trial {trial}: correlation {r}");
    }
}

fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

#[test]
fn hebbian_learning_finds_and_keeps_the_teaching_frequency() {
    let target = 0.7;
    let p = params_with(|p| p.rg.epsilon = 0.5);
    assert_eq!(p.rg.frequency, 0.9);
    let mut net = Network::new(p, &Inputs::default()).unwrap();
    let teach = |t: f64| Inputs {
        mlr_rhythm: (std::f64::consts::TAU * target * t).sin(),
        ..Inputs::default()
    };
    let learned = record(&mut net, 60.0, teach, |o| o.learned_frequency);
    let at_60 = *learned.last().unwrap();
    assert!((at_60 / target - 1.0).abs() < 0.02, "learned {at_60} Hz after 60 s");
    // the rhythm stops: the frequency stays, in the σs read-out and in the oscillation
    let mut readout = Vec::new();
    let v = record(
        &mut net,
        20.0,
        |_| Inputs::default(),
        |o| {
            readout.push(o.learned_frequency);
            o.rg[RIGHT][KNEE][EXT]
        },
    );
    for (k, f) in readout.iter().enumerate() {
        assert!(
            (f / target - 1.0).abs() < 0.02,
            "read-out {f} Hz at {} s after the rhythm stopped",
            k as f64 * DT
        );
    }
    let free = frequency(&v, 0.0, DT);
    assert!(
        (free / target - 1.0).abs() < 0.02,
        "oscillation at {free} Hz after the rhythm stopped"
    );
    // without learning (ε = 0) the teaching rhythm changes nothing of the frequency
    let mut fixed = Network::new(Params::default(), &Inputs::default()).unwrap();
    record(&mut fixed, 20.0, teach, |o| o.rg[RIGHT][HIP1][FLEX]);
    let f = fixed.outputs().learned_frequency;
    assert!((f - 0.9).abs() < 1e-12, "{f}");
}

#[test]
fn theta_mlr_five_silences_every_pf_and_the_rhythm_resumes() {
    let mut net = Network::new(Params::default(), &Inputs::default()).unwrap();
    let all_pf = |o: &Outputs| o.pf.iter().flatten().flatten().fold(0.0f64, |m, &x| m.max(x));
    let before = record(&mut net, 6.0, |_| Inputs::default(), |o| o.pf[RIGHT][HIP1][FLEX]);
    let frozen = Inputs {
        mlr_theta: 5.0,
        ..Inputs::default()
    };
    let during = record(&mut net, 4.0, |_| frozen, all_pf);
    let after_20ms = &during[19..];
    let worst = after_20ms.iter().fold(0.0f64, |m, &x| m.max(x));
    assert!(worst < 0.01, "max PF {worst} while θMLR = 5");
    let after = record(&mut net, 6.0, |_| Inputs::default(), |o| o.pf[RIGHT][HIP1][FLEX]);
    let (f0, f1) = (frequency(&before, 0.5, DT), frequency(&after, 0.5, DT));
    assert!((f1 / f0 - 1.0).abs() < 0.01, "{f0} Hz before, {f1} Hz after");
}

#[test]
fn larger_alpha_mlr_makes_pf_bursts_squarer() {
    let share_above = |alpha: f64| {
        let mut net = Network::new(Params::default(), &Inputs::default()).unwrap();
        let i = Inputs {
            mlr_alpha: alpha,
            ..Inputs::default()
        };
        let pf = record(&mut net, 10.0, |_| i, |o| o.pf[RIGHT][ANKLE][EXT]);
        pf.iter().filter(|&&x| x > 0.9).count() as f64 / pf.len() as f64
    };
    let shares: Vec<f64> = [0.5, 1.0, 2.0, 4.0].map(share_above).to_vec();
    assert!(shares.windows(2).all(|w| w[1] > w[0]), "time above 0.9: {shares:?}");
}

#[test]
fn phase_lags_match_the_phase_parameters_and_the_left_leg_is_half_a_period_behind() {
    let phases = [0.1, 0.3, 0.6, 0.85];
    let p = params_with(|p| {
        for (c, ph) in phases.iter().enumerate() {
            p.cpg[c].phase = *ph;
        }
    });
    let mut net = Network::new(p, &Inputs::default()).unwrap();
    let period = net.limit_cycle().unwrap().period;
    let mut series = vec![Vec::new(); 8];
    for _ in 0..10_000 {
        net.step(&Inputs::default(), DT).unwrap();
        for side in 0..2 {
            for c in 0..4 {
                series[side * 4 + c].push(net.outputs().rg[side][c][FLEX]);
            }
        }
    }
    for side in 0..2 {
        for c in 0..4 {
            let t0 = crossings(&series[side * 4 + c], 0.0, DT)[0] + DT;
            // a CPG started at phase φ first crosses zero upwards at (1 − φ)·T
            let measured = (1.0 - t0 / period).rem_euclid(1.0);
            let expected = (phases[c] + 0.5 * side as f64).rem_euclid(1.0);
            let d = (measured - expected).rem_euclid(1.0);
            let d = d.min(1.0 - d);
            assert!(
                d < 0.02,
                "{}.{}: phase {measured}, expected {expected}",
                SIDES[side],
                CPGS[c]
            );
        }
    }
}

/// A sensory source of the connection table.
#[derive(Debug, Clone, Copy)]
enum Source {
    Fb,
    Ff,
    Gb,
    Gf,
    /// Ia of (cpg, half)
    Ia(usize, usize),
}

fn stimulate(src: Source, side: usize, on: bool) -> Inputs {
    let mut i = Inputs::default();
    match src {
        Source::Fb => i.trunk_pitch = if on { 0.3 } else { -0.05 },
        Source::Ff => i.trunk_pitch = if on { -0.4 } else { -0.05 },
        Source::Gb => i.heel_force[side] = if on { 700.0 } else { 0.0 },
        Source::Gf => i.toe_force[side] = if on { 700.0 } else { 0.0 },
        Source::Ia(c, x) => i.fiber_velocity[side][c][x] = if on { 0.6 } else { 0.0 },
    }
    i
}

#[test]
fn every_connection_moves_its_target_in_the_stated_direction_and_nothing_else() {
    use Source::*;
    // (source, layer, target cpg, target half, sign): the table of cpg.md
    let pf_table: &[(Source, usize, usize, f64)] = &[
        (Fb, HIP1, FLEX, 1.0),
        (Ff, HIP1, EXT, 1.0),
        (Gb, HIP1, EXT, 1.0),
        (Gf, HIP1, FLEX, 1.0),
        (Ia(HIP1, FLEX), HIP2, FLEX, 1.0),
        (Gb, HIP2, EXT, 1.0),
        (Gf, HIP2, FLEX, 1.0),
        (Ia(HIP2, FLEX), KNEE, FLEX, 1.0),
        (Ia(HIP2, FLEX), KNEE, EXT, -1.0),
        (Ia(HIP2, FLEX), ANKLE, FLEX, 1.0),
        (Fb, ANKLE, FLEX, 1.0),
        (Ff, ANKLE, EXT, 1.0),
        (Gb, ANKLE, FLEX, 1.0),
        (Gf, ANKLE, EXT, 1.0),
    ];
    // sit where the PF sigmoids are steep so every input shows; steep trunk neurons so that a
    // pitch moving FB leaves FF at ~1e-9 (and the other way round)
    let p = params_with(|p| {
        for c in p.cpg.iter_mut() {
            c.pf_alpha = 2.0;
        }
        p.sensors.trunk_alpha = 200.0;
    });
    let base = Network::new(p, &Inputs::default()).unwrap();
    let sources = [Fb, Ff, Gb, Gf]
        .into_iter()
        .chain((0..4).flat_map(|c| (0..2).map(move |x| Ia(c, x))))
        .collect::<Vec<_>>();
    for side in 0..2 {
        for &src in &sources {
            let run = |on| {
                let mut n = base.clone();
                n.step(&stimulate(src, side, on), DT).unwrap();
                *n.outputs()
            };
            let (off, on) = (run(false), run(true));
            for s in 0..2 {
                for c in 0..4 {
                    for x in 0..2 {
                        let d = on.pf[s][c][x] - off.pf[s][c][x];
                        let global = matches!(src, Fb | Ff);
                        let expected = pf_table
                            .iter()
                            .filter(|e| {
                                format!("{:?}", e.0) == format!("{src:?}")
                                    && e.1 == c
                                    && e.2 == x
                                    && (global || s == side)
                            })
                            .map(|e| e.3)
                            .next();
                        let name = format!("{src:?} ({}) → {}.{}.{} PF", SIDES[side], SIDES[s], CPGS[c], HALVES[x]);
                        match expected {
                            Some(sign) => assert!(d * sign > 1e-3, "{name}: changed by {d}, expected sign {sign}"),
                            None => assert!(d.abs() < 1e-8, "{name}: not in the table, changed by {d}"),
                        }
                    }
                }
            }
            // Ia → own MN, excitatory
            if let Ia(c, x) = src {
                let d = on.mn[side][c][x] - off.mn[side][c][x];
                assert!(
                    d > 1e-3,
                    "Ia → own MN {}.{}.{}: changed by {d}",
                    SIDES[side],
                    CPGS[c],
                    HALVES[x]
                );
            }
        }
    }
}

#[test]
fn runs_are_bit_identical_and_clones_independent() {
    let run = || {
        let mut net = Network::new(Params::default(), &Inputs::default()).unwrap();
        let mut other = net.clone();
        other
            .step(
                &Inputs {
                    mlr_theta: 5.0,
                    ..Inputs::default()
                },
                DT,
            )
            .unwrap();
        record(
            &mut net,
            3.0,
            |t| Inputs {
                heel_force: [300.0 * t, 0.0],
                ..Inputs::default()
            },
            |o| o.excitation[LEFT][ANKLE][EXT],
        )
    };
    let (a, b) = (run(), run());
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
}

#[test]
fn bad_parameters_and_inputs_are_named() {
    let e = Network::new(params_with(|p| p.rg.tau_m = 0.0), &Inputs::default()).unwrap_err();
    assert!(e.0.contains("rg.tau_m"), "{e}");
    let e = Network::new(params_with(|p| p.cpg[KNEE].phase = 1.5), &Inputs::default()).unwrap_err();
    assert!(e.0.contains("knee.phase"), "{e}");
    let e = Network::new(params_with(|p| p.weights.ankle_gf = -1.0), &Inputs::default()).unwrap_err();
    assert!(e.0.contains("ankle.w_gf"), "{e}");
    let mut net = Network::new(Params::default(), &Inputs::default()).unwrap();
    assert!(net
        .step(
            &Inputs {
                trunk_pitch: f64::NAN,
                ..Inputs::default()
            },
            DT
        )
        .is_err());
    assert!(net.step(&Inputs::default(), 0.0).is_err());
    assert!(net.step(&Inputs::default(), -1.0).is_err());
}

/// Inputs with the feet loaded by `right`·BW and `left`·BW (heel and toe halves).
fn feet_load(right: f64, left: f64) -> Inputs {
    let bw = SensorParams::default().body_weight;
    Inputs {
        heel_force: [0.5 * right * bw, 0.5 * left * bw],
        toe_force: [0.5 * right * bw, 0.5 * left * bw],
        ..Inputs::default()
    }
}

/// The right foot loaded by `load`·BW, the left unloaded.
fn right_foot_load(load: f64) -> Inputs {
    feet_load(load, 0.0)
}

/// A network whose legs have swung unloaded for 0.7 s (the rhythm running freely), and its cycle.
fn swinging_freely(p: Params) -> (Network, rhythm::LimitCycle) {
    let mut net = Network::new(p, &feet_load(0.0, 0.0)).unwrap();
    let cycle = *net.limit_cycle().unwrap();
    for _ in 0..700 {
        net.step(&feet_load(0.0, 0.0), 0.001).unwrap();
    }
    (net, cycle)
}

#[test]
fn touchdown_resets_the_legs_phases_only_when_switched_on() {
    for reset in [false, true] {
        let p = params_with(|p| {
            p.stance.reset = reset;
            p.stance.reset_phase = 0.25;
        });
        let (mut net, cycle) = swinging_freely(p);
        assert_eq!(net.stance(), [false, false]);
        let left_before = *net.rg_state(LEFT, HIP1);
        let free = {
            let mut n = net.clone();
            n.step(&right_foot_load(0.0), 0.02).unwrap();
            *n.rg_state(RIGHT, KNEE)
        };
        // the load filter (10 ms) crosses load_on within the step of 20 ms
        net.step(&right_foot_load(1.0), 0.02).unwrap();
        assert_eq!(net.stance(), [true, false]);
        let knee = net.rg_state(RIGHT, KNEE);
        let target = rhythm::state_at_phase(&p.rg, &cycle, p.cpg[KNEE].phase + 0.25);
        if reset {
            assert_eq!((knee.v, knee.q), (target.v, target.q), "reset to the touchdown phase");
        } else {
            assert!((knee.v[0] - target.v[0]).abs() > 1e-3, "no reset when switched off");
            assert_eq!(*knee, free, "the free rhythm continues");
        }
        // the unloaded leg is never reset
        assert_ne!(net.rg_state(LEFT, HIP1).v, left_before.v);
    }
}

#[test]
fn legs_loaded_at_once_keep_their_antiphase_only_with_the_contralateral_reset() {
    for contra in [false, true] {
        let p = params_with(|p| {
            p.stance.reset = true;
            p.stance.reset_phase = 0.25;
            p.stance.reset_contra = contra;
        });
        let (mut net, cycle) = swinging_freely(p);
        // both feet touch down in the same step (a body hanging in the harness)
        net.step(&feet_load(1.0, 1.0), 0.02).unwrap();
        assert_eq!(net.stance(), [true, true]);
        let at = |shift: f64| rhythm::state_at_phase(&p.rg, &cycle, p.cpg[HIP1].phase + 0.25 + shift);
        let (right, left) = (*net.rg_state(RIGHT, HIP1), *net.rg_state(LEFT, HIP1));
        if contra {
            // the right leg touched down first and was reset to its touchdown state, the left
            // one in the same step half a period on: antiphase
            let (td, half) = (at(0.0), at(0.5));
            assert_eq!((right.v, right.q), (td.v, td.q));
            assert_eq!((left.v, left.q), (half.v, half.q));
            assert!((right.v[0] - left.v[0]).abs() > 0.1);
        } else {
            // each was reset to the same touchdown state: one phase from now on
            assert_eq!((right.v, right.q), (left.v, left.q));
        }
    }
}

#[test]
fn a_load_early_in_the_swing_is_a_stumble_met_by_knee_flexion_and_dorsiflexion() {
    let run = |stumble_flexion: f64| {
        let mut p = params_with(|p| {
            p.stance.reset = true;
            p.stance.swing_min = 0.3;
        });
        p.reflex.enabled = true;
        p.reflex.stumble_flexion = stumble_flexion;
        p.reflex.prestim = [[0.0; 2]; 4];
        // no CPG drive onto the knee and ankle groups: they show the reflex alone
        p.cpg[KNEE].w_m = 0.0;
        p.cpg[ANKLE].w_m = 0.0;
        let mut net = Network::new(p, &right_foot_load(1.0)).unwrap();
        // stance, then lift-off (≈ 0.12 s, after the load filter) and swing
        for k in 0..300 {
            net.step(&right_foot_load(if k < 100 { 1.0 } else { 0.0 }), 0.001)
                .unwrap();
        }
        assert_eq!(net.stance(), [false, false]);
        let before = *net.rg_state(RIGHT, KNEE);
        // the toes catch the ground ≈ 0.2 s into the swing: after the dwell, before swing_min
        for _ in 0..50 {
            net.step(&right_foot_load(0.5), 0.001).unwrap();
        }
        let caught = (net.stance(), *net.rg_state(RIGHT, KNEE), *net.outputs());
        // clear again, then the real touchdown after swing_min
        for _ in 0..100 {
            net.step(&right_foot_load(0.0), 0.001).unwrap();
        }
        for _ in 0..30 {
            net.step(&right_foot_load(1.0), 0.001).unwrap();
        }
        (before, caught, net.stance())
    };
    let (before, (stance, knee, with), touchdown) = run(0.3);
    assert_eq!(stance, [false, false], "a stumble is no touchdown");
    assert_ne!(knee.v, before.v);
    assert_eq!(touchdown, [true, false], "the load after swing_min is");
    let (_, (_, knee_off, without), _) = run(0.0);
    assert_eq!(knee_off, knee, "and resets no phase");
    // the elevating response: BFSH and TA of the stumbling leg, nothing else
    assert!((with.bfsh_excitation[RIGHT] - without.bfsh_excitation[RIGHT] - 0.3).abs() < 1e-12);
    assert!((with.excitation[RIGHT][ANKLE][FLEX] - without.excitation[RIGHT][ANKLE][FLEX] - 0.3).abs() < 1e-12);
    assert_eq!(with.excitation[RIGHT][KNEE], without.excitation[RIGHT][KNEE]);
    assert_eq!(with.excitation[LEFT], without.excitation[LEFT]);
}

#[test]
fn the_seeds_configuration_ignores_the_reflex_inputs() {
    let base = Params::default();
    assert!(!base.reflex.enabled && !base.stance.reset);
    let run = |perturb: bool| {
        let mut net = Network::new(base, &Inputs::default()).unwrap();
        let mut i = right_foot_load(0.6);
        if perturb {
            i.force = [[[0.7; 2]; 4]; 2];
            i.fiber_length = [[[1.3; 2]; 4]; 2];
            i.knee_angle = [0.05; 2];
            i.knee_speed = [-1.0; 2];
            i.trunk_pitch_speed = 0.4;
        }
        for _ in 0..500 {
            net.step(&i, 0.001).unwrap();
        }
        *net.outputs()
    };
    let (a, b) = (run(false), run(true));
    assert_eq!(a.excitation, b.excitation);
    assert_eq!(a.reflex, [[[0.0; 2]; 4]; 2]);
    // BFSH gets exactly its group's excitation
    for o in [a, b] {
        assert_eq!(o.bfsh_excitation, [0, 1].map(|s| o.excitation[s][KNEE][FLEX]));
    }
}

#[test]
fn the_swing_knee_law_drives_bfsh_of_the_swing_leg_alone() {
    let mut p = Params::default();
    p.reflex.enabled = true;
    p.reflex.swing_knee_kp = 1.0;
    p.reflex.swing_knee_kd = 0.0;
    // no CPG or prestimulation drive: the knee flexors' group is silent
    p.cpg[KNEE].w_m = 0.0;
    p.reflex.prestim = [[0.0; 2]; 4];
    p.reflex.swing_knee_angle = 1.0;
    // the default placement target 0.35 + 0.1·1 m/s, 0.3 rad of fade: full drive below 0.15
    p.reflex.swing_knee_release = 0.3;
    let mut i = right_foot_load(1.0);
    i.forward_speed = 1.0;
    i.knee_angle = [0.2, 0.4];
    i.hip_angle = [-0.2, 0.0];
    // upright trunk: the thigh angle to the vertical is the hip flexion
    i.trunk_pitch = 0.0;
    let mut net = Network::new(p, &i).unwrap();
    for _ in 0..30 {
        net.step(&i, 0.001).unwrap();
    }
    assert_eq!(net.stance(), [true, false]);
    let o = *net.outputs();
    // stance leg: its group's excitation; swing leg: 1·(1 − 0.4) on a silent group
    assert_eq!(o.bfsh_excitation[RIGHT], o.excitation[RIGHT][KNEE][FLEX]);
    assert_eq!(o.excitation[LEFT][KNEE][FLEX], 0.0);
    assert!(
        (o.bfsh_excitation[LEFT] - 0.6).abs() < 1e-12,
        "{}",
        o.bfsh_excitation[LEFT]
    );
    // the gastrocnemii's group is untouched: the same as without the law
    let mut off = p;
    off.reflex.swing_knee_kp = 0.0;
    let mut net_off = Network::new(off, &i).unwrap();
    for _ in 0..30 {
        net_off.step(&i, 0.001).unwrap();
    }
    assert_eq!(net_off.outputs().excitation, o.excitation);
    // the thigh swung to its target: released
    i.hip_angle[LEFT] = 0.46;
    for _ in 0..30 {
        net.step(&i, 0.001).unwrap();
    }
    let o = net.outputs();
    assert_eq!(o.bfsh_excitation[LEFT], o.excitation[LEFT][KNEE][FLEX]);
}

#[test]
fn bfsh_takes_only_its_share_of_the_gastrocnemius_force_feedback() {
    let mut p = Params::default();
    p.reflex.enabled = true;
    p.reflex.prestim = [[0.0; 2]; 4];
    p.reflex.prestim[KNEE][FLEX] = 0.1;
    p.cpg.iter_mut().for_each(|c| c.w_m = 0.0);
    let mut i = right_foot_load(1.0);
    i.force[RIGHT][KNEE][FLEX] = 0.5;
    let run = |bfsh_gas: f64| {
        let mut q = p;
        q.reflex.bfsh_gas = bfsh_gas;
        let mut net = Network::new(q, &i).unwrap();
        for _ in 0..40 {
            net.step(&i, 0.001).unwrap();
        }
        assert_eq!(net.stance(), [true, false]);
        *net.outputs()
    };
    let (whole, half, none) = (run(1.0), run(0.5), run(0.0));
    // the stance leg's group: prestimulation + G_gas·F_GAS = 0.1 + 1.1·0.5, whatever b is
    let group = 0.1 + 1.1 * 0.5;
    for o in [whole, half, none] {
        assert!((o.excitation[RIGHT][KNEE][FLEX] - group).abs() < 1e-12);
        assert_eq!(o.excitation, whole.excitation);
    }
    // BFSH: b of it (bit-identical to the group at b = 1); the swing leg's prestimulation alike
    assert_eq!(whole.bfsh_excitation, [0, 1].map(|s| whole.excitation[s][KNEE][FLEX]));
    assert!((half.bfsh_excitation[RIGHT] - 0.5 * group).abs() < 1e-12);
    assert!((half.bfsh_excitation[LEFT] - 0.05).abs() < 1e-12);
    assert_eq!(none.bfsh_excitation, [0.0, 0.0]);
}

/// The reflex layer alone on the motoneurons: no prestimulation, no CPG drive.
fn reflexes_alone() -> Params {
    let mut p = Params::default();
    p.reflex.enabled = true;
    p.reflex.prestim = [[0.0; 2]; 4];
    p.cpg.iter_mut().for_each(|c| c.w_m = 0.0);
    p
}

#[test]
fn reflex_drive_reaches_the_excitation_with_its_delay_and_gate() {
    let p = reflexes_alone();
    let mut net = Network::new(p, &right_foot_load(1.0)).unwrap();
    assert_eq!(net.stance(), [true, false]);
    // a step of soleus force at t = 0: the drive follows 20 ms later (ankle delay)
    let mut i = right_foot_load(1.0);
    i.force[RIGHT][ANKLE][EXT] = 0.5;
    let mut first = None;
    for k in 1..=40 {
        net.step(&i, 0.001).unwrap();
        if first.is_none() && net.outputs().excitation[RIGHT][ANKLE][EXT] > 0.0 {
            first = Some(k);
        }
    }
    let first = first.expect("soleus excited");
    assert!((20..=21).contains(&first), "soleus reflex after {first} ms");
    assert!((net.outputs().excitation[RIGHT][ANKLE][EXT] - 1.2 * 0.5).abs() < 1e-12);
    // θMLR = 5 gates it off
    i.mlr_theta = 5.0;
    net.step(&i, 0.001).unwrap();
    assert_eq!(net.outputs().excitation[RIGHT][ANKLE][EXT], 0.0);
}

/// The reflex layer on, gated off fully at θMLR = 1: the tonic layer's tests freeze with it.
fn reflexes_gated_at_one() -> Params {
    let mut p = Params::default();
    p.reflex.enabled = true;
    p.reflex.gate_theta = 1.0;
    p
}

#[test]
fn the_tonic_layer_holds_the_posture_only_while_the_rhythm_is_blocked() {
    let p = reflexes_gated_at_one();
    let mut tonic = p;
    tonic.tonic = TonicParams {
        enabled: true,
        tau: 0.1,
        knee_kp: 2.0,
        knee_ref: 0.1,
        level: [[0.0, 0.05], [0.0, 0.05], [0.0, 0.2], [0.0, 0.3]],
        ..p.tonic
    };
    let walking = |theta: f64| Inputs {
        mlr_theta: theta,
        knee_angle: [0.3; 2],
        ..right_foot_load(0.6)
    };
    let run = |p: Params, theta: &dyn Fn(usize) -> f64| outputs_over(p, 3000, |k| walking(theta(k)));
    // walking (θ = 0): the layer changes nothing, bit for bit
    assert_eq!(run(p, &|_| 0.0), run(tonic, &|_| 0.0));
    // frozen from step 1000 to 2000: the seed's layer goes silent, the tonic one holds the soleus
    // at its level and the vasti at level + k·(φ − φ_ref), reached over tau
    let freeze = |k: usize| if (1000..2000).contains(&k) { 5.0 } else { 0.0 };
    let (silent, held) = (run(p, &freeze), run(tonic, &freeze));
    let sol = |o: &Outputs| o.excitation[LEFT][ANKLE][EXT];
    let vas = |o: &Outputs| o.excitation[LEFT][KNEE][EXT];
    assert!(sol(&silent[1990]) < 0.05 && vas(&silent[1990]) < 0.05);
    assert!(
        (sol(&held[1990]) - sol(&silent[1990]) - 0.3).abs() < 1e-3,
        "{}",
        sol(&held[1990])
    );
    assert!((vas(&held[1990]) - vas(&silent[1990]) - (0.2 + 2.0 * 0.2)).abs() < 1e-3);
    // one time constant in: 1 − 1/e of the level
    let rise = sol(&held[1099]) - sol(&silent[1099]);
    assert!((rise - 0.3 * (1.0 - (-1.0f64).exp())).abs() < 0.01, "{rise}");
    // the tonic layer gives BFSH nothing (the reflexes' share left by the lag aside)
    for side in [RIGHT, LEFT] {
        assert!((held[1990].bfsh_excitation[side] - silent[1990].bfsh_excitation[side]).abs() < 1e-3);
    }
    // and fades out over tau after the freeze
    assert!(sol(&held[2999]) - sol(&silent[2999]) < 0.3 * 1e-3);
}

#[test]
fn the_stance_lock_stands_both_legs_while_frozen_and_slow_and_holds_until_the_body_moves_off() {
    let mut p = reflexes_gated_at_one();
    p.tonic = TonicParams {
        enabled: true,
        lock_speed: 0.3,
        level: [[0.0; 2], [0.0; 2], [0.0; 2], [0.0, 0.3]],
        ..p.tonic
    };
    // the walk keeps the soleus silent (gain 0): the tonic drive is a pathway of its own
    p.gain[ANKLE][EXT] = 0.0;
    let freeze = |k: usize| if (100..1000).contains(&k) { 5.0 } else { 0.0 };
    let inputs = |speed: f64| {
        move |k: usize| Inputs {
            mlr_theta: freeze(k),
            forward_speed: speed,
            ..right_foot_load(0.6)
        }
    };
    let stance = |o: &Outputs| o.stance;
    // moving at 0.5 m/s the lock never comes: the left foot, unloaded, swings throughout
    let moving = outputs_over(p, 1200, inputs(0.5));
    assert!(moving.iter().all(|o| stance(o) == [1.0, 0.0]));
    assert_eq!(
        moving[900].excitation[LEFT][ANKLE][EXT], 0.0,
        "no posture before the lock"
    );
    // slow: frozen, both legs stand, the silent soleus holds the posture; the lock lets go with
    // the block, and the unloaded leg swings again
    let slow = outputs_over(p, 1200, inputs(0.1));
    assert_eq!(stance(&slow[50]), [1.0, 0.0]);
    assert_eq!(stance(&slow[101]), [1.0, 1.0]);
    assert_eq!(stance(&slow[999]), [1.0, 1.0]);
    assert!((slow[900].excitation[LEFT][ANKLE][EXT] - 0.3).abs() < 1e-12);
    assert_eq!(stance(&slow[1199]), [1.0, 0.0]);
    // with a go speed the lock outlasts the freeze until the body moves off
    let mut go = p;
    go.tonic.go_speed = 0.2;
    let standing = outputs_over(go, 1200, inputs(0.1));
    assert_eq!(stance(&standing[1199]), [1.0, 1.0]);
    assert!(
        standing[1199].excitation[LEFT][ANKLE][EXT] >= 0.15,
        "the posture at half weight at least"
    );
    let off = outputs_over(go, 1200, |k| Inputs {
        forward_speed: if k < 1000 { 0.1 } else { 0.25 },
        ..inputs(0.1)(k)
    });
    assert_eq!(stance(&off[1199]), [1.0, 0.0]);
}

#[test]
fn with_lead_front_the_front_leg_takes_the_first_swing_at_the_locks_release() {
    let mut p = reflexes_gated_at_one();
    p.reflex.swing_init = 0.2;
    p.tonic = TonicParams {
        enabled: true,
        lock_speed: 0.3,
        ..p.tonic
    };
    // both feet loaded, the left 30 cm ahead; frozen over steps 100-499, still
    let inputs = |k: usize| Inputs {
        mlr_theta: if (100..500).contains(&k) { 5.0 } else { 0.0 },
        ankle_x: [0.0, 0.3],
        ..feet_load(0.6, 0.6)
    };
    let swing_init = |p: Params| {
        let o = outputs_over(p, 700, inputs);
        o[699].reflex[LEFT][HIP1][FLEX] - o[699].reflex[RIGHT][HIP1][FLEX]
    };
    // without the rule neither leg's stance began first: none is trailing
    assert_eq!(swing_init(p), 0.0);
    let mut front = p;
    front.tonic.lead_front = true;
    assert!((swing_init(front) - 0.2).abs() < 1e-12, "{}", swing_init(front));
}

#[test]
fn the_gait_initiation_lowers_the_support_of_the_leg_the_release_makes_trailing() {
    let mut p = reflexes_gated_at_one();
    p.tonic = TonicParams {
        enabled: true,
        lock_speed: 0.3,
        go_speed: 0.2,
        lead_front: true,
        level: [[0.0; 2], [0.0, 0.2], [0.0; 2], [0.0, 0.3]],
        ..p.tonic
    };
    // both feet loaded, the left 30 cm ahead; frozen over steps 100-499, then still and locked
    // (slower than go_speed) as the block falls at once
    let inputs = |k: usize| Inputs {
        mlr_theta: if (100..500).contains(&k) { 5.0 } else { 0.0 },
        ankle_x: [0.0, 0.3],
        forward_speed: 0.1,
        ..feet_load(0.6, 0.6)
    };
    let run = |u: f64| {
        let mut q = p;
        q.tonic.go_unload = u;
        outputs_over(q, 700, inputs)
    };
    let (kept, unloaded) = (run(0.0), run(0.75));
    // frozen (the block up) the stand is the same, whatever go_unload is
    assert_eq!(kept[..500], unloaded[..500]);
    assert_eq!(unloaded[699].stance, [1.0, 1.0], "still locked");
    // the front (left) leg, trailing at the release, keeps a quarter of its support's reflexes and
    // posture (the soleus' tonic level 0.3 at the lock's half weight among them); the other all
    let (k, u) = (&kept[699], &unloaded[699]);
    for (c, x) in [(KNEE, EXT), (ANKLE, EXT), (HIP1, EXT), (HIP2, EXT)] {
        assert!((u.reflex[LEFT][c][x] - 0.25 * k.reflex[LEFT][c][x]).abs() < 1e-12);
        assert_eq!(u.excitation[RIGHT][c][x], k.excitation[RIGHT][c][x]);
    }
    let sol = |o: &Outputs| o.excitation[LEFT][ANKLE][EXT];
    assert!(
        (sol(k) - sol(u) - 0.75 * (0.5 * 0.3 + k.reflex[LEFT][ANKLE][EXT])).abs() < 1e-9,
        "{} → {}",
        sol(k),
        sol(u)
    );
    // the knee flexors (the gastrocnemii lift the leg) are not support
    assert_eq!(u.excitation[LEFT][KNEE][FLEX], k.excitation[LEFT][KNEE][FLEX]);
}

#[test]
fn the_speed_layer_changes_nothing_at_its_reference_and_pushes_off_harder_for_a_faster_request() {
    let p = reflexes_alone();
    let mut layer = p;
    layer.speed = SpeedParams {
        enabled: true,
        reference: 1.2,
        push_ff: 0.5,
        lean_ff: 0.1,
        ..p.speed
    };
    let inputs = |requested: f64| {
        let mut i = right_foot_load(1.0);
        i.force[RIGHT][ANKLE][EXT] = 0.5;
        i.forward_speed = 1.2;
        i.mlr_speed = requested;
        i
    };
    let run = |p: Params, requested: f64| outputs_over(p, 100, |_| inputs(requested));
    // requested = the reference = the speed walked: the set's own reflexes, bit for bit
    assert_eq!(run(p, 1.2), run(layer, 1.2));
    // off, the request reaches nothing
    assert_eq!(run(p, 1.2), run(p, 1.6));
    // 0.4 m/s faster: the soleus' force feedback × (1 + 0.5·0.4)
    let sol = |o: &[Outputs]| o[99].excitation[RIGHT][ANKLE][EXT];
    assert!((sol(&run(p, 1.6)) - 1.2 * 0.5).abs() < 1e-12);
    assert!((sol(&run(layer, 1.6)) - 1.2 * 1.2 * 0.5).abs() < 1e-12);
    // a request must be a speed
    let mut net = Network::new(layer, &inputs(1.2)).unwrap();
    let e = net.step(&inputs(-1.0), DT).unwrap_err().0;
    assert!(e.contains("mlr.speed = -1"), "{e}");
}
