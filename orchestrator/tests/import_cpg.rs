//! The importer on the project's packaged cpg.fmu (`cargo xtask test` packages it first).

use orchestrator::fmu::{Fmu, Instance};
use std::path::PathBuf;

fn cpg_fmu() -> PathBuf {
    let dir = std::env::var_os("GAIT_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu"));
    let path = dir.join("cpg.fmu");
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package cpg` (or `cargo xtask test`)",
        path.display()
    );
    path
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.variable(name).unwrap().value_reference
}

fn initialized(fmu: &Fmu, name: &str) -> Instance {
    let mut i = fmu.instantiate(name).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn run(i: &mut Instance, t0: f64, n: usize, outs: &[u32], rhythm: u32) -> Vec<f64> {
    let mut rows = Vec::new();
    let mut buf = vec![0.0; outs.len()];
    for k in 0..n {
        let t = t0 + k as f64 * 1e-3;
        i.set_real(&[rhythm], &[(4.4 * t).sin()]).unwrap();
        i.do_step(t, 1e-3).unwrap();
        i.get_real(outs, &mut buf).unwrap();
        rows.extend_from_slice(&buf);
    }
    rows
}

#[test]
fn saved_state_restored_in_another_instance_continues_bit_exactly() {
    let fmu = Fmu::load(&cpg_fmu()).unwrap();
    let outs = [
        vr(&fmu, "r.knee.ext.pf"),
        vr(&fmu, "l.ankle.flex.excitation"),
        vr(&fmu, "rg.learned_frequency"),
    ];
    let rhythm = vr(&fmu, "mlr.rhythm");
    let mut a = fmu.instantiate("a").unwrap();
    a.set_real(&[vr(&fmu, "rg.epsilon")], &[0.5]).unwrap();
    a.setup_experiment(0.0, None).unwrap();
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    run(&mut a, 0.0, 1500, &outs, rhythm);
    let saved = a.save_state().unwrap();
    let tail_a = run(&mut a, 1.5, 1500, &outs, rhythm);
    let mut b = fmu.instantiate("b").unwrap();
    b.restore_state(&saved).unwrap();
    let tail_b = run(&mut b, 1.5, 1500, &outs, rhythm);
    assert!(tail_a.iter().zip(&tail_b).all(|(x, y)| x.to_bits() == y.to_bits()));
}

#[test]
fn errors_carry_the_fmus_message() {
    let fmu = Fmu::load(&cpg_fmu()).unwrap();
    let mut i = initialized(&fmu, "i");
    let e = i.get_real(&[100_000], &mut [0.0]).unwrap_err();
    assert!(
        e.to_string().contains("fmi2GetReal returned Error")
            && e.to_string().contains("unknown value reference 100000"),
        "{e}"
    );
    let e = i.do_step(3.0, 1e-3).unwrap_err();
    assert!(e.to_string().contains("at time 0"), "{e}");
    assert!(fmu
        .variable("no.such.thing")
        .unwrap_err()
        .to_string()
        .contains("no.such.thing"));
}

#[test]
fn a_missing_fmu_is_named() {
    let e = Fmu::load(std::path::Path::new("/nonexistent/x.fmu")).err().unwrap();
    assert!(e.to_string().contains("/nonexistent/x.fmu"), "{e}");
}
