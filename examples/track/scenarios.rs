// The tracking runs: their references, plants and control settings.

use core::f64::consts::PI;

use kinematics::control::{ControlOptions, Damping, Reference};
use kinematics::{Control, FkOptions, IkOptions, Kinematics, PlanarPose, SpatialPose};
use nalgebra::{Rotation3, SVector, Vector3, Vector6};

use super::legs::{ThreeRpr, ThreeRprJoints, ThreeRprParams, ThreeRprReference};
use super::sim::{Loop, Sample, run};
use super::stewart;

/// The 3-RPR's control loop settings.
type ThreeRprLoop = Loop<{ ThreeRpr::TASK_ROWS }, { ThreeRpr::N_ACTIVE }>;

/// One run of the loop.
pub(crate) struct Scenario {
    pub(crate) name: &'static str,
    pub(crate) file: &'static str,
    pub(crate) d_max: f64,
    pub(crate) run: fn() -> (Vec<Sample>, Option<String>),
}

pub(crate) fn all() -> Vec<Scenario> {
    vec![
        Scenario {
            name: "3-RPR: circle with orientation",
            file: "track_3rpr",
            d_max: D_MAX,
            run: three_rpr_circle,
        },
        Scenario {
            name: "3-RPR: a circle partly out of the actuators' reach",
            file: "track_3rpr_out_of_reach",
            d_max: D_MAX,
            run: three_rpr_out_of_reach,
        },
        Scenario {
            name: "Stewart-Gough 6-UPS: circle with a rocking platform",
            file: "track_stewart",
            d_max: D_MAX,
            run: stewart_circle,
        },
    ]
}

/// Control period 2 ms (500 Hz), proportional gain 20 /s.
pub(crate) const DT: f64 = 0.002;
pub(crate) const GAIN: f64 = 20.0;
/// The clamp: 5 cm (rotations weighted by a characteristic length).
pub(crate) const D_MAX: f64 = 0.05;
/// Characteristic length of both mechanisms' platforms.
pub(crate) const LENGTH: f64 = 0.5;

pub(crate) fn three_rpr_params() -> ThreeRprParams<f64> {
    super::legs::general_params()
}

/// A planar circle of radius `r` about `(cx, cy)` in `period` seconds from
/// its lowest point, the orientation rocking by `rock` about 0.3 rad; with
/// its exact derivatives.
pub(crate) fn planar_circle(
    cx: f64,
    cy: f64,
    r: f64,
    rock: f64,
    period: f64,
) -> impl Fn(f64) -> ThreeRprReference<f64> {
    move |t| {
        let w = 2.0 * PI / period;
        let (s, c) = (w * t - PI / 2.0).sin_cos();
        Reference {
            pose: PlanarPose::new(cx + r * c, cy + r * s, 0.3 + rock * s),
            velocity: Vector3::new(-r * w * s, r * w * c, rock * w * c),
            acceleration: Vector3::new(-r * w * w * c, -r * w * w * s, -rock * w * w * s),
        }
    }
}

pub(crate) fn three_rpr_loop(damping: Damping<f64>, lower: f64, upper: f64) -> ThreeRprLoop {
    Loop {
        dt: DT,
        gain: GAIN,
        lower: SVector::repeat(lower),
        upper: SVector::repeat(upper),
        options: ControlOptions {
            d_max: D_MAX,
            damping,
            weights: ThreeRpr::task_weights(LENGTH),
            fk: FkOptions::default(),
        },
    }
}

/// The joints closed at the reference's start, by IK.
fn start_three_rpr(pose: &PlanarPose<f64>) -> Option<ThreeRprJoints<f64>> {
    let seed = super::legs::general_seed();
    ThreeRpr::inverse_kinematics(pose, &seed, &three_rpr_params(), &IkOptions::default())
        .ok()
        .map(|ik| ik.q_c)
}

/// A run on the 3-RPR of `seconds`, starting on the reference.
pub(crate) fn run_three_rpr(
    reference: impl Fn(f64) -> ThreeRprReference<f64>,
    setup: &ThreeRprLoop,
    seconds: f64,
) -> (Vec<Sample>, Option<String>) {
    let Some(q_c) = start_three_rpr(&reference(0.0).pose) else {
        return (Vec::new(), Some("no IK at the start".into()));
    };
    let steps = (seconds / setup.dt).round() as usize;
    run(
        ThreeRpr,
        &three_rpr_params(),
        q_c,
        setup,
        steps,
        reference,
        |p| (p.x, p.y),
    )
}

/// The in-reach run: travel 0.5-3.5, light fixed damping.
pub(crate) fn circle_setup() -> ThreeRprLoop {
    three_rpr_loop(Damping::Fixed { lambda: 1e-4 }, 0.5, 3.5)
}

fn three_rpr_circle() -> (Vec<Sample>, Option<String>) {
    run_three_rpr(planar_circle(1.5, 1.2, 0.2, 0.1, 4.0), &circle_setup(), 8.0)
}

/// Actuator travel 1.2-2.4: the circle's far side is out of reach; the
/// clamp bounds each step, and the damping of `J*` switches on where
/// `σ_min(W J_c)` falls under 0.45.
pub(crate) fn out_of_reach_setup() -> ThreeRprLoop {
    three_rpr_loop(
        Damping::Adaptive {
            lambda_max: 0.1,
            epsilon: 0.45,
        },
        1.2,
        2.4,
    )
}

/// The circle of the out-of-reach run.
pub(crate) fn out_of_reach_reference() -> impl Fn(f64) -> ThreeRprReference<f64> {
    planar_circle(1.5, 1.3, 0.6, 0.2, 6.0)
}

fn three_rpr_out_of_reach() -> (Vec<Sample>, Option<String>) {
    run_three_rpr(out_of_reach_reference(), &out_of_reach_setup(), 12.0)
}

/// A circle of radius 8 cm in the horizontal plane, bobbing ±3 cm, the
/// platform rocking ±0.1 rad about x; travel 0.7-1.5.
pub(crate) fn stewart_reference(t: f64) -> stewart::StewartReference<f64> {
    let (r, bob, rock, period) = (0.08, 0.03, 0.1, 4.0);
    let w = 2.0 * PI / period;
    let (s, c) = (w * t).sin_cos();
    let (s2, c2) = (2.0 * w * t).sin_cos();
    let rotation = Rotation3::new(Vector3::new(rock * s, 0.0, 0.0));
    Reference {
        pose: SpatialPose::new(
            Vector3::new(r * c, r * s, 1.0 + bob * s2),
            *rotation.matrix(),
        ),
        velocity: Vector6::new(
            -r * w * s,
            r * w * c,
            2.0 * bob * w * c2,
            rock * w * c,
            0.0,
            0.0,
        ),
        acceleration: Vector6::new(
            -r * w * w * c,
            -r * w * w * s,
            -4.0 * bob * w * w * s2,
            -rock * w * w * s,
            0.0,
            0.0,
        ),
    }
}

pub(crate) fn run_stewart(seconds: f64) -> (Vec<Sample>, Option<String>) {
    let params = stewart::params();
    let Ok(ik) = stewart::Stewart::inverse_kinematics(
        &stewart_reference(0.0).pose,
        &stewart::seed(),
        &params,
        &IkOptions::default(),
    ) else {
        return (Vec::new(), Some("no IK at the start".into()));
    };
    let setup = Loop {
        dt: DT,
        gain: GAIN,
        lower: SVector::repeat(0.7),
        upper: SVector::repeat(1.5),
        options: ControlOptions {
            d_max: D_MAX,
            damping: Damping::Fixed { lambda: 1e-4 },
            weights: stewart::Stewart::task_weights(LENGTH),
            fk: FkOptions::default(),
        },
    };
    let steps = (seconds / DT).round() as usize;
    run(
        stewart::Stewart,
        &params,
        ik.q_c,
        &setup,
        steps,
        stewart_reference,
        |p| (p.position.x, p.position.y),
    )
}

fn stewart_circle() -> (Vec<Sample>, Option<String>) {
    run_stewart(8.0)
}
