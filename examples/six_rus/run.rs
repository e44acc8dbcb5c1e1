// The 6-RUS driven from poses, as a motion simulator is: each cycle the
// reference pose goes through inverse kinematics (in the declared working
// modes) to the six motor angles, and forward kinematics says where those
// motors put the platform: from a pose guess (home) at start-up, then from
// the previous cycle's joints.

use core::f64::consts::TAU;

use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, Kinematics, SpatialPose};
use nalgebra::{Rotation3, Vector3, Vector6};

use super::mechanism::*;

/// The cycle, s, and the run's length.
pub(crate) const DT: f64 = 0.005;
pub(crate) const SECONDS: f64 = 4.0;

/// The reference: heave of ±2 cm at 0.5 Hz, roll of ±0.08 rad at 0.25 Hz,
/// pitch of ±0.05 rad at 0.75 Hz, and a slow yaw of ±0.04 rad.
pub(crate) fn reference(t: f64) -> SpatialPose<f64> {
    let wave = |amplitude: f64, hz: f64| amplitude * (TAU * hz * t).sin();
    let p = Vector3::new(0.0, 0.0, HOME_HEIGHT + wave(0.02, 0.5));
    let w = Vector3::new(wave(0.08, 0.25), wave(0.05, 0.75), wave(0.04, 0.2));
    SpatialPose::new(p, *Rotation3::new(w).matrix())
}

/// One cycle, as recorded.
pub(crate) struct Sample {
    pub(crate) t: f64,
    /// The reference's and forward kinematics' height, m.
    pub(crate) z: (f64, f64),
    /// The reference's and forward kinematics' roll (rotation vector's x), rad.
    pub(crate) roll: (f64, f64),
    /// The six motor angles, rad.
    pub(crate) motors: Vector6<f64>,
    /// `‖reference ⊖ forward kinematics‖` on all six rows.
    pub(crate) error: f64,
}

/// The run, or the first cycle whose inverse or forward kinematics did not
/// converge.
pub(crate) fn run() -> Result<Vec<Sample>, String> {
    let params = params();
    let mut q_c = seed();
    let start = SixRus::inverse_kinematics(&reference(0.0), &q_c, &params, &IkOptions::default())
        .map_err(|e| e.to_string())?;
    let mut previous = SixRus::forward_kinematics_from_pose(
        &start.q_a,
        &level(HOME_HEIGHT),
        &params,
        &FkOptions::default(),
    )
    .map_err(|e| e.to_string())?
    .q_c;
    let steps = (SECONDS / DT).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * DT;
        let x = reference(t);
        let ik = SixRus::inverse_kinematics(&x, &q_c, &params, &IkOptions::default())
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        if ik.status != IkStatus::Converged {
            return Err(format!("t = {t:.3} s: inverse kinematics {:?}", ik.status));
        }
        q_c = ik.q_c;
        let fk = SixRus::forward_kinematics(
            &ik.q_a,
            &SixRus::passive(&previous),
            &params,
            &FkOptions::default(),
        )
        .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        if fk.status != FkStatus::Converged {
            return Err(format!("t = {t:.3} s: forward kinematics {:?}", fk.status));
        }
        previous = fk.q_c;
        let w = |p: &SpatialPose<f64>| kinematics::log_so3(p.rotation.matrix());
        samples.push(Sample {
            t,
            z: (x.position.z, fk.pose.position.z),
            roll: (w(&x).x, w(&fk.pose).x),
            motors: ik.q_a,
            error: SixRus::pose_error(&x, &fk.pose).norm(),
        });
    }
    Ok(samples)
}
