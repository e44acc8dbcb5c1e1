//! Test support: a seeded generator, an independent numeric chain evaluator,
//! and the pose differences finite-difference checks need.
#![allow(dead_code, unreachable_pub, missing_docs)]

use kinematics::control::{ControlOptions, JointState, Reference};
use kinematics::{Control, PlanarPose, SpatialPose};
use nalgebra::{Rotation3, SVector, Unit, Vector3};

mod rng;
pub use rng::Rng;

/// One elementary transform, evaluated numerically: the oracle the
/// generated code is checked against. Axes need not be unit.
#[derive(Clone, Copy, Debug)]
pub enum Elem {
    Translate([f64; 3]),
    Rotate([f64; 3], f64),
    Revolute([f64; 3]),
    Prismatic([f64; 3]),
}

/// The pose of a chain at `q`: the product of its transforms, at run time.
pub fn chain_pose(chain: &[Elem], q: &[f64]) -> (Vector3<f64>, Rotation3<f64>) {
    let mut p = Vector3::zeros();
    let mut r = Rotation3::identity();
    let mut joints = q.iter();
    let rot = |axis: [f64; 3], angle: f64| {
        Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::from(axis)), angle)
    };
    for e in chain {
        match *e {
            Elem::Translate(t) => p += r * Vector3::from(t),
            Elem::Rotate(a, angle) => r *= rot(a, angle),
            Elem::Revolute(a) => r *= rot(a, *joints.next().expect("joint value")),
            Elem::Prismatic(a) => {
                p += r * Vector3::from(a).normalize() * *joints.next().expect("joint value")
            }
        }
    }
    (p, r)
}

/// What the checks need of a pose type.
pub trait TestPose<const M: usize>: Copy {
    /// Position and rotation, planar poses lifted into space.
    fn iso(&self) -> (Vector3<f64>, Rotation3<f64>);
    /// `self ⊖ other` as an M-vector: planar component differences (φ is
    /// continuous, not wrapped); spatial `(Δp, vee(log(R_self R_otherᵀ)))`.
    fn minus(&self, other: &Self) -> SVector<f64, M>;
    /// The position, in f64.
    fn position(&self) -> Vector3<f64> {
        self.iso().0
    }
}

macro_rules! test_pose {
    ($t:ty) => {
        impl TestPose<3> for PlanarPose<$t> {
            fn iso(&self) -> (Vector3<f64>, Rotation3<f64>) {
                let (x, y, phi) = (self.x as f64, self.y as f64, self.phi as f64);
                (
                    Vector3::new(x, y, 0.0),
                    Rotation3::from_axis_angle(&Vector3::z_axis(), phi),
                )
            }
            fn minus(&self, o: &Self) -> SVector<f64, 3> {
                (self.to_vector() - o.to_vector()).cast()
            }
        }

        impl TestPose<6> for SpatialPose<$t> {
            fn iso(&self) -> (Vector3<f64>, Rotation3<f64>) {
                (
                    self.position.cast(),
                    Rotation3::from_matrix_unchecked(self.rotation.matrix().cast()),
                )
            }
            fn minus(&self, o: &Self) -> SVector<f64, 6> {
                let (p, r) = self.iso();
                let (po, ro) = o.iso();
                let w = log_map(&(r * ro.inverse()));
                SVector::<f64, 6>::from_iterator((p - po).iter().chain(w.iter()).copied())
            }
        }
    };
}

test_pose!(f64);
test_pose!(f32);

/// The rotation vector of `r` (the log map of SO(3)), accurate for small
/// angles, where `acos` of the trace is not.
pub fn log_map(r: &Rotation3<f64>) -> Vector3<f64> {
    let m = r.matrix();
    let v = Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    ) / 2.0;
    let s = v.norm();
    let c = (m.trace() - 1.0) / 2.0;
    let theta = s.atan2(c);
    if s < 1e-9 {
        v * (1.0 + theta * theta / 6.0)
    } else if theta > 3.0 {
        // Near π the antisymmetric part vanishes; Rotation3 is accurate there.
        r.scaled_axis()
    } else {
        v * (theta / s)
    }
}

/// `max(1, |x|)`: the scale relative tolerances are taken against.
pub fn scale(x: f64) -> f64 {
    x.abs().max(1.0)
}

/// `steps` control steps toward a still `reference` from the joints `q_c`,
/// each correction `Δq_a` applied whole to the actuators: the actuators,
/// the joints and the task error (before the clamp) of the last step.
#[allow(clippy::type_complexity)]
pub fn drive<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    reference: &Reference<f64, M::Pose<f64>, NT>,
    mut q_c: SVector<f64, NC>,
    params: &M::Params<f64>,
    options: &ControlOptions<f64, NT>,
    steps: usize,
) -> (SVector<f64, NA>, SVector<f64, NC>, f64)
where
    M: Control<K, NC, NA, NP, R, NT>,
{
    let mut state = JointState {
        q: M::active(&q_c),
        q_dot: SVector::zeros(),
        q_ddot: SVector::zeros(),
    };
    let mut last = f64::INFINITY;
    for _ in 0..steps {
        let step = M::control_step(reference, &state, &q_c, params, options).expect("a step");
        q_c = step.forward.fk.q_c;
        last = step.unclamped_norm;
        state.q += step.correction.dq;
    }
    (state.q, q_c, last)
}

/// Inverse kinematics of `target` from `seed` with the legs' closed forms
/// and without them (every leg iterating): the largest difference of an
/// actuator between the two answers (revolute ones the shorter way round)
/// where both converged; `None` where the iteration did not, or where a
/// leg is within 0.05 (σ_min of its Jacobian) of a singularity of its
/// joints. (Passive joints may differ: a universal joint takes a direction
/// in two ways, and the iteration does not always end on the one nearer
/// the seed, which the closed form takes.)
pub fn closed_form_gap<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    target: &M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
) -> Option<f64>
where
    M: kinematics::Kinematics<K, NC, NA, NP, R>,
{
    use kinematics::{IkOptions, IkStatus, JointKind};
    let report = IkOptions {
        singularity_report: true,
        ..IkOptions::default()
    };
    let closed = M::inverse_kinematics(target, seed, params, &report).ok()?;
    if closed
        .legs
        .worst
        .is_some_and(|w| w.conditioning.sigma_min < 0.05)
    {
        return None;
    }
    let iterated = IkOptions {
        closed_form: false,
        ..IkOptions::default()
    };
    let numeric = M::inverse_kinematics(target, seed, params, &iterated).ok()?;
    if numeric.status != IkStatus::Converged {
        return None;
    }
    assert_eq!(
        closed.status,
        IkStatus::Converged,
        "{}: {target:?}",
        M::NAME
    );
    let gap = M::JOINTS
        .iter()
        .zip(closed.q_c.iter().zip(numeric.q_c.iter()))
        .filter(|(j, _)| j.active)
        .map(|(j, (&a, &b))| match j.kind {
            JointKind::Revolute => kinematics::wrap_angle(a - b).abs(),
            JointKind::Prismatic => (a - b).abs(),
        })
        .fold(0.0, f64::max);
    Some(gap)
}

/// A pose up to `reach` metres along each axis and up to `degrees` about a
/// random axis from `centre`: a guess of it, or a jump from it.
pub fn around(
    centre: &SpatialPose<f64>,
    reach: f64,
    degrees: f64,
    rng: &mut Rng,
) -> SpatialPose<f64> {
    let axis = Vector3::from_fn(|_, _| rng.uniform(-1.0, 1.0)).normalize();
    let turn = Rotation3::new(axis * rng.uniform(0.0, degrees.to_radians()));
    let shift = Vector3::from_fn(|_, _| rng.uniform(-reach, reach));
    SpatialPose::new(centre.position + shift, *(turn * centre.rotation).matrix())
}

/// Forward kinematics on the pose from `guess` against the passive-joint
/// method's answer `fk` at the same actuators, and the differentials of
/// both along `q_a_dot`: the largest pose difference, and the largest
/// difference of `J_c` and of `J̇_c` relative to their size. With
/// redundant actuators the two `J_c` are different left inverses of
/// `J_inv`, equal only on the actuator rates that keep the loop closed:
/// then `J_c q̇_a` is compared for such a `q_a_dot`, and `J̇_c` not at all
/// (zero). `None` when the mechanism has no task-space method.
pub fn task_space_gap<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    fk: &kinematics::ForwardKinematics<f64, M::Pose<f64>, NC>,
    guess: &M::Pose<f64>,
    q_a_dot: &SVector<f64, NA>,
    params: &M::Params<f64>,
) -> Option<[f64; 3]>
where
    M: kinematics::Kinematics<K, NC, NA, NP, R>,
{
    use kinematics::{DifferentialOptions, FkOptions, FkStatus};
    if !M::TASK_SPACE {
        return None;
    }
    let q_a = M::active(&fk.q_c);
    let pose = M::forward_kinematics_task_space(&q_a, guess, params, &FkOptions::default())
        .expect("finite");
    assert_eq!(
        pose.status,
        FkStatus::Converged,
        "{}: task-space FK at {:?} from {guess:?}: {pose:?}",
        M::NAME,
        fk.pose
    );
    let options = DifferentialOptions::default();
    let by_pose = M::task_space_differential(&pose, Some(q_a_dot), &options).expect("regular");
    let by_joints = M::differential(&fk.q_c, Some(q_a_dot), params, &options).expect("regular");
    let relative = |a: &nalgebra::SMatrix<f64, K, NA>, b: &nalgebra::SMatrix<f64, K, NA>| {
        (a - b).amax() / b.amax().max(1.0)
    };
    let pose_gap = M::pose_error(&fk.pose, &pose.pose).amax();
    if NA > K {
        let (a, b) = (by_pose.jacobian * q_a_dot, by_joints.jacobian * q_a_dot);
        return Some([pose_gap, (a - b).amax() / b.amax().max(1.0), 0.0]);
    }
    Some([
        pose_gap,
        relative(&by_pose.jacobian, &by_joints.jacobian),
        relative(&by_pose.jacobian_dot, &by_joints.jacobian_dot),
    ])
}
