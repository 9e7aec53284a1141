//! Forged FMU states, for the FMU crates' fuzz tests of their restore: an instance's saved state
//! edited (values overwritten, bytes of the model's own state flipped, that state cut short) with
//! its checksum made good, so that only the layer's and the model's own checks stand between the
//! forgery and a run.

use crate::instance::Instance;
use crate::model::Model;
use crate::state::{decode_instance, encode_instance};

/// What a forgery does to a saved state; positions wrap around the lengths.
#[derive(Debug, Clone, Default)]
pub struct Forgery {
    /// (position among the values, new value)
    pub values: Vec<(usize, f64)>,
    /// (position in the model's state, bits flipped)
    pub model_bytes: Vec<(usize, u8)>,
    /// cut the model's state to this length
    pub cut: Option<usize>,
}

/// Forge the current state of `instance` and restore it. Refused (by the deserialization check
/// or by the restore), the instance must be unchanged; accepted, it takes one step, whatever that
/// step returns. An error says how a refused state changed the instance.
pub fn restore_forged<M: Model>(instance: &mut Instance<M>, forgery: &Forgery) -> Result<(), String> {
    let mut saved = decode_instance(instance.save_state().bytes(), M::info().guid)?;
    for &(at, v) in &forgery.values {
        let n = saved.values.len();
        saved.values[at % n] = v;
    }
    for &(at, bits) in &forgery.model_bytes {
        let n = saved.model.len();
        saved.model[at % n] ^= bits;
    }
    if let Some(c) = forgery.cut {
        let n = saved.model.len();
        saved.model.truncate(c % n);
    }
    let forged = encode_instance(&saved);
    let before = instance.values().clone();
    let Ok(snapshot) = Instance::<M>::check_serialized(&forged) else {
        return Ok(());
    };
    if instance.restore_state(&snapshot).is_ok() {
        let t = instance.time();
        let _ = instance.do_step(t, 1e-3);
    } else if instance.values() != &before {
        return Err("a refused state changed the instance's values".into());
    }
    Ok(())
}
