//! Mechanisms read from MJCF files (`mechanism! { … from mjcf(…) }`): the
//! legs are the body tree's paths from the base to the bodies the
//! `<equality>` constraints join to the platform, the closure comes from
//! the constraints, the active joints from the `<actuator>`s. Each is
//! checked against the same robot written in the leg language.

use fixtures::five_bar;
use fixtures::robot_files;
use fixtures::stewart;
use fixtures::three_rpr;

use crate::common;
use common::Rng;
use kinematics::prelude::*;
use kinematics::{
    Differential, DifferentialOptions, FkOptions, FkStatus, IkOptions, IkStatus, PlanarPose,
    SpatialPose,
};
use nalgebra::{SMatrix, SVector, Vector3};
use robot_files::StewartFromFile;

kinematics::mechanism! {
    /// The 3-RPR of `examples/three_rpr` (`examples/robots/three_rpr.xml`):
    /// two legs end in connect constraints, the third carries its last
    /// hinge and is welded to the platform, so the loops close on the
    /// platform's whole pose.
    pub planar mechanism ThreeRprFile from mjcf("examples/robots/three_rpr.xml") {
        task: x, y, phi;
    }
}

kinematics::mechanism! {
    /// The five-bar of `examples/five_bar` (`examples/robots/five_bar.xml`):
    /// one connect constraint joins the forearms' ends, so the loop closes on
    /// that point's position; the platform is the right forearm, whose leg
    /// comes first.
    pub planar mechanism FiveBarFile from mjcf("examples/robots/five_bar.xml") {
        task: x, y;
    }
}

kinematics::mechanism! {
    /// The same five-bar drawn in the x-z plane, its hinges about `−y`
    /// (`examples/robots/five_bar_xz.xml`), each forearm's frame at its
    /// middle and its elbow hinge behind it (a joint's `pos`): read in that
    /// plane, its `(x, y)` the file's `(x, z)`.
    pub planar mechanism FiveBarXzFile from mjcf("examples/robots/five_bar_xz.xml") {
        task: x, y;
    }
}

/// The larger of the largest difference of `a` and `b` and of `a`'s
/// largest entry, for relative comparisons.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// The largest gaps seen between a mechanism read from a file and the
/// written one, and (`within`) the bounds every such mechanism meets.
/// Inverse kinematics is in closed form and `J_c` one solve, so the
/// actuators and `J_c` differ by the rounding of the file's numbers (its
/// decimal angles, the poses composed from them) as the loop's conditioning
/// carries it: 1e-14. `J̇_c` is a second derivative through two solves, and
/// forward kinematics stops when its correction is within 2e-14 of the
/// pose's size (docs/math.md, "When Newton stops"): 5e-14.
#[derive(Default)]
struct Gaps {
    actuators: f64,
    pose: f64,
    jacobian: f64,
    jacobian_dot: f64,
}

impl Gaps {
    /// `J_c` and `J̇_c` of the written mechanism and of the file's, the
    /// file's columns put in the written one's order by `columns`.
    fn differentials<const K: usize, const NA: usize, const P: usize, const Q: usize>(
        &mut self,
        written: &Differential<f64, K, NA, P>,
        file: &Differential<f64, K, NA, Q>,
        columns: impl Fn(&SMatrix<f64, K, NA>) -> SMatrix<f64, K, NA>,
    ) {
        let gap = |a: &SMatrix<f64, K, NA>, b: &SMatrix<f64, K, NA>| {
            relative(a.as_slice(), columns(b).as_slice())
        };
        self.jacobian = self.jacobian.max(gap(&written.jacobian, &file.jacobian));
        self.jacobian_dot = self
            .jacobian_dot
            .max(gap(&written.jacobian_dot, &file.jacobian_dot));
    }

    fn within(&self) {
        let Gaps {
            actuators,
            pose,
            jacobian,
            jacobian_dot,
        } = *self;
        eprintln!("actuators {actuators:e}, pose {pose:e}, J_c {jacobian:e}, J̇_c {jacobian_dot:e}");
        assert!(actuators < 1e-14 && jacobian < 1e-14, "actuators or J_c");
        assert!(
            pose < 5e-14 && jacobian_dot < 5e-14,
            "forward kinematics or J̇_c"
        );
    }
}

#[test]
fn the_stewart_platform_from_its_file_is_the_written_one() {
    let params = stewart::params();
    let mut rng = Rng::new(1702);
    let mut gaps = Gaps::default();
    // The file's joints at its home pose: every hinge and slide at its
    // reference value, every ball joint at zero.
    let file_seed = StewartFromFile::home();
    for _ in 0..100 {
        let target = stewart::pose(core::array::from_fn(|_| rng.uniform(0.0, 1.0)));
        let ik = stewart::Stewart::inverse_kinematics(
            &target,
            &stewart::seed(),
            &params,
            &IkOptions::default(),
        )
        .expect("finite");
        let file_ik = StewartFromFile::inverse_kinematics(
            &target,
            &file_seed,
            &Default::default(),
            &IkOptions::default(),
        )
        .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged);
        assert_eq!(file_ik.status, IkStatus::Converged, "{target:?}");
        let q_a = stewart::Stewart::active(&ik.q_c);
        let file_q_a = StewartFromFile::active(&file_ik.q_c);
        gaps.actuators = gaps
            .actuators
            .max(relative(q_a.as_slice(), file_q_a.as_slice()));
        // Forward kinematics from a guess off the pose, on the file's
        // mechanism: the target again.
        let guess = SpatialPose::new(
            target.position + Vector3::new(0.02, -0.01, 0.015),
            *target.rotation.matrix(),
        );
        let fk = StewartFromFile::forward_kinematics_from_pose(
            &q_a,
            &guess,
            &Default::default(),
            &FkOptions::default(),
        )
        .expect("finite");
        assert_eq!(fk.status, FkStatus::Converged);
        gaps.pose = gaps
            .pose
            .max(StewartFromFile::pose_error(&fk.pose, &target).amax());
        let rates = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-0.1, 0.1));
        let options = DifferentialOptions::default();
        let d = stewart::Stewart::differential(&ik.q_c, Some(&rates), &params, &options)
            .expect("regular");
        let file_d = StewartFromFile::differential(
            &file_ik.q_c,
            Some(&rates),
            &Default::default(),
            &options,
        )
        .expect("regular");
        gaps.differentials(&d, &file_d, |m| *m);
    }
    gaps.within();
}

#[test]
fn the_three_rpr_from_its_file_is_the_written_one() {
    let params = three_rpr::general_params();
    let mut rng = Rng::new(1703);
    let mut gaps = Gaps::default();
    for _ in 0..100 {
        let target = PlanarPose::new(
            1.5 + rng.uniform(-0.2, 0.2),
            1.2 + rng.uniform(-0.2, 0.2),
            0.3 + rng.uniform(-0.2, 0.2),
        );
        let options = IkOptions::default();
        let ik = three_rpr::ThreeRpr::inverse_kinematics(
            &target,
            &three_rpr::general_seed(),
            &params,
            &options,
        )
        .expect("finite");
        let file_ik = ThreeRprFile::inverse_kinematics(
            &target,
            &ThreeRprFile::home(),
            &Default::default(),
            &options,
        )
        .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged);
        assert_eq!(file_ik.status, IkStatus::Converged, "{target:?}");
        let q_a = three_rpr::ThreeRpr::active(&ik.q_c);
        gaps.actuators = gaps.actuators.max(relative(
            q_a.as_slice(),
            ThreeRprFile::active(&file_ik.q_c).as_slice(),
        ));
        let guess = PlanarPose::new(target.x + 0.01, target.y - 0.01, target.phi + 0.01);
        let fk = ThreeRprFile::forward_kinematics_from_pose(
            &q_a,
            &guess,
            &Default::default(),
            &FkOptions::default(),
        )
        .expect("finite");
        assert_eq!(fk.status, FkStatus::Converged);
        gaps.pose = gaps
            .pose
            .max(ThreeRprFile::pose_error(&fk.pose, &target).amax());
        let rates = SVector::<f64, 3>::from_fn(|_, _| rng.uniform(-0.1, 0.1));
        let options = DifferentialOptions::default();
        let d = three_rpr::ThreeRpr::differential(&ik.q_c, Some(&rates), &params, &options)
            .expect("regular");
        let file_d =
            ThreeRprFile::differential(&file_ik.q_c, Some(&rates), &Default::default(), &options)
                .expect("regular");
        gaps.differentials(&d, &file_d, |m| *m);
    }
    gaps.within();
}

/// The angles the file draws the five-bar's shoulders at (its hinges'
/// zero), left and right.
const FIVE_BAR_SHOULDERS: [f64; 2] = [2.164046368755176, 0.977546284834617];

#[test]
fn the_five_bar_from_its_file_is_the_written_one() {
    use core::f64::consts::TAU;
    let params = five_bar::params();
    // The file's legs: the right arm (the platform's), then the left.
    assert_eq!(FiveBarFileRightFore::JOINTS[0].name, "right_shoulder");
    assert_eq!(FiveBarFileLeftFore::JOINTS[0].name, "left_shoulder");
    let swap = |v: &SVector<f64, 2>| SVector::<f64, 2>::new(v[1], v[0]);
    let mut rng = Rng::new(1704);
    let mut gaps = Gaps::default();
    for _ in 0..100 {
        let target = five_bar::pose([rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0)]);
        let options = IkOptions::default();
        let ik =
            five_bar::FiveBar::inverse_kinematics(&target, &five_bar::seed(), &params, &options)
                .expect("finite");
        let file_ik = FiveBarFile::inverse_kinematics(
            &target,
            &FiveBarFile::home(),
            &Default::default(),
            &options,
        )
        .expect("finite");
        assert_eq!(ik.status, IkStatus::Converged);
        assert_eq!(file_ik.status, IkStatus::Converged, "{target:?}");
        // The file's shoulder angles are from where it draws them.
        let q_a = five_bar::FiveBar::active(&ik.q_c);
        let file_q_a = swap(&FiveBarFile::active(&file_ik.q_c));
        for i in 0..2 {
            let turn = q_a[i] - (file_q_a[i] + FIVE_BAR_SHOULDERS[i]);
            gaps.actuators = gaps
                .actuators
                .max((turn - TAU * (turn / TAU).round()).abs());
        }
        let guess = PlanarPose::new(target.x + 0.01, target.y - 0.01, 0.0);
        let fk = FiveBarFile::forward_kinematics_from_pose(
            &swap(&file_q_a),
            &guess,
            &Default::default(),
            &FkOptions::default(),
        )
        .expect("finite");
        assert_eq!(fk.status, FkStatus::Converged);
        gaps.pose = gaps.pose.max(
            (fk.pose.x - target.x)
                .abs()
                .max((fk.pose.y - target.y).abs()),
        );
        let rates = SVector::<f64, 2>::from_fn(|_, _| rng.uniform(-0.1, 0.1));
        let options = DifferentialOptions::default();
        let d = five_bar::FiveBar::differential(&ik.q_c, Some(&rates), &params, &options)
            .expect("regular");
        let file_d = FiveBarFile::differential(
            &file_ik.q_c,
            Some(&swap(&rates)),
            &Default::default(),
            &options,
        )
        .expect("regular");
        gaps.differentials(&d, &file_d, |m| {
            SMatrix::<f64, 2, 2>::from_columns(&[m.column(1), m.column(0)])
        });
    }
    gaps.within();
}

#[test]
fn a_planar_mechanism_in_the_x_z_plane_reads_as_in_the_x_y_plane() {
    let mut rng = Rng::new(1706);
    let (mut actuators, mut jacobian) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let target = five_bar::pose([rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0)]);
        let options = IkOptions::default();
        let xy = FiveBarFile::inverse_kinematics(
            &target,
            &FiveBarFile::home(),
            &Default::default(),
            &options,
        )
        .expect("finite");
        let xz = FiveBarXzFile::inverse_kinematics(
            &target,
            &FiveBarXzFile::home(),
            &Default::default(),
            &options,
        )
        .expect("finite");
        assert_eq!(xz.status, IkStatus::Converged, "{target:?}");
        actuators = actuators.max(relative(
            FiveBarFile::active(&xy.q_c).as_slice(),
            FiveBarXzFile::active(&xz.q_c).as_slice(),
        ));
        let options = DifferentialOptions::default();
        let d = FiveBarFile::differential(&xy.q_c, None, &Default::default(), &options)
            .expect("regular");
        let d_xz = FiveBarXzFile::differential(&xz.q_c, None, &Default::default(), &options)
            .expect("regular");
        jacobian = jacobian.max(relative(d.jacobian.as_slice(), d_xz.jacobian.as_slice()));
    }
    eprintln!("actuators {actuators:e}, J_c {jacobian:e}");
    assert!(actuators < 1e-14 && jacobian < 1e-14);
}
