//! The example's run: every reference reached in the declared mode.

use super::run;

#[test]
fn the_example_run_reaches_every_reference() {
    // 800 cycles driven from poses: inverse kinematics converged in the
    // declared mode each cycle, and forward kinematics of its motors (from
    // the previous cycle's joints) at the reference.
    let samples = run::run().expect("every cycle converges");
    assert_eq!(samples.len(), 800);
    let worst = samples.iter().map(|s| s.error).fold(0.0, f64::max);
    assert!(worst < 1e-10, "{worst}");
    // The motors swing by about half a radian either way.
    let swing = samples.iter().map(|s| s.motors.amax()).fold(0.0, f64::max);
    assert!((0.3..0.8).contains(&swing), "{swing}");
}
