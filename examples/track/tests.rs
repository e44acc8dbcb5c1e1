//! Short runs of the tracking loop, so that it cannot silently diverge.
//!
//! With the reference velocity fed forward and a proportional gain `K` on
//! the joint error, the loop's error settles at the lag of one Euler step of
//! the plant: about `‖ẍ_ref‖ dt / K`. For the 3-RPR circle (radius 0.2 m,
//! period 4 s) that is 0.49 m/s² · 2 ms / 20 s⁻¹ ≈ 5e-5 m, for the Stewart
//! circle (0.08 m, 4 s, bobbing 3 cm twice a turn) ≈ 3e-5 m; the bounds are
//! twice those. Out of the actuators' reach the error is large but bounded,
//! and it falls back once the reference is reachable again.

use super::{scenarios, sim};

fn settled(samples: &[sim::Sample], after: f64) -> f64 {
    samples
        .iter()
        .filter(|s| s.t >= after)
        .map(|s| s.error)
        .fold(0.0, f64::max)
}

#[test]
fn three_rpr_tracks_its_circle() {
    let setup = scenarios::circle_setup();
    let (samples, stopped) = scenarios::run_three_rpr(
        scenarios::planar_circle(1.5, 1.2, 0.2, 0.1, 4.0),
        &setup,
        2.0,
    );
    assert!(stopped.is_none(), "{stopped:?}");
    assert_eq!(samples.len(), 1000);
    let worst = settled(&samples, 0.5);
    let last = samples.last().map_or(f64::NAN, |s| s.error);
    assert!(worst <= 1e-4, "worst settled error {worst:e}");
    assert!(last <= 1e-4, "final error {last:e}");
    for s in samples.iter().filter(|s| s.t >= 0.5) {
        let (r, a) = (s.reference_xy, s.achieved_xy);
        assert!(
            (r.0 - a.0).hypot(r.1 - a.1) <= 1e-4,
            "at t = {}: {r:?} vs {a:?}",
            s.t
        );
        assert!(
            s.sigma_type_two > 0.05 && s.sigma_type_one > 0.1,
            "the circle stays clear of singularities"
        );
        assert!(s.sigma_jacobian > 0.1);
        assert_eq!(s.lambda, 1e-4);
    }
}

#[test]
fn stewart_tracks_its_circle() {
    let (samples, stopped) = scenarios::run_stewart(1.0);
    assert!(stopped.is_none(), "{stopped:?}");
    let worst = settled(&samples, 0.5);
    assert!(worst <= 6e-5, "worst settled error {worst:e}");
}

#[test]
fn out_of_reach_the_loop_stays_bounded_and_recovers() {
    let (samples, stopped) = scenarios::run_three_rpr(
        scenarios::out_of_reach_reference(),
        &scenarios::out_of_reach_setup(),
        6.0,
    );
    assert!(stopped.is_none(), "{stopped:?}");
    assert!(
        samples
            .iter()
            .all(|s| s.error.is_finite() && s.q_a.iter().all(|q| q.is_finite()))
    );
    assert!(
        samples.iter().any(|s| s.clamped),
        "the reference leaves the reach, so the clamp must act"
    );
    assert!(
        samples.iter().any(|s| s.lambda > 0.0),
        "and the damping must switch on"
    );
    assert!(
        samples
            .iter()
            .filter(|s| s.sigma_jacobian >= 0.45)
            .all(|s| s.lambda == 0.0)
    );
    let worst = samples.iter().map(|s| s.error).fold(0.0, f64::max);
    assert!(worst < 1.5, "error {worst} beyond the circle's size");
    // Back in reach at the end of the turn, the loop tracks again.
    let back = samples
        .iter()
        .filter(|s| s.t > 5.5)
        .map(|s| s.error)
        .fold(f64::INFINITY, f64::min);
    assert!(back < 1e-3, "no recovery: {back}");
}
