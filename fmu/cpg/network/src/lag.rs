//! The first-order lag the layers' slow signals share (the tonic block, the speed layer's
//! request and measured speed).

/// One exact step of `dt` of a first-order lag of time constant `tau` from `x` towards `input`
/// held over the step (`tau` ≤ 0: the input at once). The ground load's low-pass
/// ([`crate::sensors::low_pass`]) takes the same step written as x + (1 − e)·(u − x), whose last
/// bits differ; it keeps that form so that the seed's signals stay bit for bit.
pub fn first_order(x: f64, input: f64, tau: f64, dt: f64) -> f64 {
    if tau <= 0.0 {
        input
    } else {
        input + (x - input) * (-dt / tau).exp()
    }
}
