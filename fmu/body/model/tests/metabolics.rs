//! The body's metabolic rates against OpenSim 4.6's probes (`tools/metabolics_oracle.py` wrote
//! `data/metabolics_opensim.csv` from the Rajagopal 2016 model): every muscle state within 5 %
//! or 1 W of OpenSim's, whichever is larger, for both models.

use body_model::data::ModelData;
use body_model::metabolics::{bhargava2004, umberger2010, Energetics, Instant};

const ORACLE: &str = include_str!("../../data/metabolics_opensim.csv");

#[test]
fn rates_match_opensims_probes_on_every_state() {
    let data = ModelData::load();
    let mut r = csv::Reader::from_reader(ORACLE.as_bytes());
    let headers = r.headers().unwrap().clone();
    let col = |name: &str| {
        headers
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let (muscle, fmax, lopt, vmax) = (
        col("muscle"),
        col("max_isometric_force"),
        col("optimal_fiber_length"),
        col("max_contraction_velocity"),
    );
    let (u, a, l, v, fa, fp, fl) = (
        col("excitation"),
        col("activation"),
        col("normalized_fiber_length"),
        col("fiber_velocity"),
        col("active_fiber_force"),
        col("passive_fiber_force"),
        col("active_force_length_multiplier"),
    );
    let (mass, umberger, bhargava) = (col("umberger_mass"), col("umberger_rate"), col("bhargava_rate"));
    let (mut rows, mut shortening, mut lengthening, mut worst) = (0, 0, 0, (0.0f64, String::new()));
    for rec in r.records() {
        let rec = rec.unwrap();
        let x = |i: usize| rec[i].parse::<f64>().unwrap();
        let name = &rec[muscle];
        // the oracle's muscle is the body's: the same strength and fiber length
        let own = data.muscles.iter().find(|m| m.name == *name).expect("a body muscle");
        assert!((own.max_force - x(fmax)).abs() < 1e-6 * own.max_force, "{name}: Fmax");
        assert!((own.optimal_fiber_length - x(lopt)).abs() < 1e-9, "{name}: l_opt");
        let e = Energetics {
            max_velocity: x(vmax),
            ..Energetics::new(own.max_force, own.optimal_fiber_length, own.slow_twitch)
        };
        assert!(
            (e.mass - x(mass)).abs() < 1e-6 * e.mass,
            "{name}: mass {} vs {}",
            e.mass,
            x(mass)
        );
        let s = Instant {
            excitation: x(u),
            activation: x(a),
            normalized_length: x(l),
            velocity: x(v),
            active_force: x(fa),
            passive_force: x(fp),
            force_length: x(fl),
        };
        for (model, ours, theirs) in [
            ("Umberger 2010", umberger2010(&e, &s), x(umberger)),
            ("Bhargava 2004", bhargava2004(&e, &s), x(bhargava)),
        ] {
            let off = (ours - theirs).abs();
            assert!(
                off <= (0.05 * theirs.abs()).max(1.0),
                "{model}, {name}, state {}: {ours} W here, {theirs} W in OpenSim",
                &rec[0]
            );
            let relative = off / theirs.abs().max(1.0);
            if relative > worst.0 {
                worst = (relative, format!("{model} {name} state {}", &rec[0]));
            }
        }
        rows += 1;
        shortening += (s.velocity < 0.0) as usize;
        lengthening += (s.velocity > 0.0) as usize;
    }
    assert!(rows >= 30 * 44, "{rows} states");
    assert!(
        shortening > 100 && lengthening > 100,
        "{shortening} shortening, {lengthening} lengthening"
    );
    eprintln!(
        "{rows} muscle states; worst relative difference {:.2e} ({})",
        worst.0, worst.1
    );
}
