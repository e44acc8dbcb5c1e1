//! Legs read from URDF files (`leg! { … from urdf(…) }`): the chain from
//! the base link to the tip link, every `<origin>` folded into constants,
//! the joints' axes and limits as the file gives them. Checked against the
//! `k` crate reading the same file with its own parser (urdf-rs), and
//! against the same legs written out.

use kinematics::{JointKind, Leg};
use nalgebra::SVector;

use crate::common;
use common::Rng;

kinematics::leg! {
    /// The UR5 of `examples/robots/ur5.urdf`, from its world link.
    pub spatial leg Ur5 from urdf("examples/robots/ur5.urdf", base = "world", tip = "tool0") {
        active shoulder_pan_joint, shoulder_lift_joint, elbow_joint;
        active wrist_1_joint, wrist_2_joint, wrist_3_joint;
    }
}

kinematics::leg! {
    /// The same arm from its base link to the wrist, the wrist passive.
    pub spatial leg Ur5Arm from urdf("examples/robots/ur5.urdf", base = "base_link", tip = "wrist_2_link") {
        active shoulder_pan_joint, shoulder_lift_joint, elbow_joint;
    }
}

const FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/robots/ur5.urdf");

/// `k`'s pose of `link` at the joints `q` (its joints in the file's order),
/// in this crate's nalgebra (`k` has its own).
fn k_pose(link: &str, q: &[f64]) -> nalgebra::Isometry3<f64> {
    let chain = k::Chain::<f64>::from_urdf_file(FILE).expect("k reads the file");
    chain.set_joint_positions_clamped(q);
    chain.update_transforms();
    let t = chain
        .find_link(link)
        .and_then(|node| node.world_transform())
        .expect("the link");
    let (p, r) = (t.translation.vector, t.rotation.coords);
    nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(p.x, p.y, p.z),
        nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}

#[test]
fn the_urdf_arm_is_where_k_puts_it() {
    let mut rng = Rng::new(1701);
    for _ in 0..200 {
        let q = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        let pose = Ur5::pose(&q, &());
        let expected = k_pose("tool0", q.as_slice());
        let position = (pose.position - expected.translation.vector).amax();
        let rotation =
            (pose.rotation.matrix() - expected.rotation.to_rotation_matrix().matrix()).amax();
        assert!(
            position < 1e-12 && rotation < 1e-12,
            "{q}: {position:e}, {rotation:e}"
        );
        // From the base link, the world joint's offset is not in the leg.
        let arm = Ur5Arm::pose(&q.fixed_rows::<5>(0).into_owned(), &());
        let base = k_pose("base_link", q.as_slice());
        let wrist = base.inverse() * k_pose("wrist_2_link", q.as_slice());
        assert!(
            (arm.position - wrist.translation.vector).amax() < 1e-12,
            "{q}"
        );
        assert!(
            (arm.rotation.matrix() - wrist.rotation.to_rotation_matrix().matrix()).amax() < 1e-12,
            "{q}"
        );
    }
}

#[test]
fn the_joints_take_their_names_kinds_and_limits_from_the_file() {
    let joints = Ur5::JOINTS;
    let names: Vec<&str> = joints.iter().map(|j| j.name).collect();
    assert_eq!(
        names,
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    assert!(
        joints
            .iter()
            .all(|j| j.active && j.kind == JointKind::Revolute)
    );
    let elbow = joints[2].limits.expect("the elbow's travel");
    // (The file's numbers, as it writes them.)
    let file: f64 = "3.14159265".parse().unwrap();
    assert_eq!((elbow.lower, elbow.upper), (-file, file));
    // `continuous`: no travel.
    assert!(joints[5].limits.is_none());
    let arm = Ur5Arm::JOINTS;
    assert_eq!(arm.len(), 5);
    assert_eq!(
        arm.iter().map(|j| j.active).collect::<Vec<_>>(),
        [true, true, true, false, false]
    );
}

kinematics::leg! {
    /// The UR5 of `examples/robots/ur5.urdf` written out as one types
    /// it from the file: each joint's origin a frame (translations alone
    /// where the origin does not turn), each axis named.
    pub spatial leg Ur5Written {
        frame(xyz = (0.1, -0.2, 0.05), rpy = (0.1, -0.2, 0.3));
        translate(0.0, 0.0, 0.089159);
        revolute shoulder_pan_joint about z, active, limits(-6.2831853, 6.2831853);
        frame(xyz = (0.0, 0.13585, 0.0), rpy = (0.0, 1.570796325, 0.0));
        revolute shoulder_lift_joint about y, active, limits(-6.2831853, 6.2831853);
        translate(0.0, -0.1197, 0.425);
        revolute elbow_joint about y, active, limits(-3.14159265, 3.14159265);
        frame(xyz = (0.0, 0.0, 0.39225), rpy = (0.0, 1.570796325, 0.0));
        revolute wrist_1_joint about y, active, limits(-6.2831853, 6.2831853);
        translate(0.0, 0.093, 0.0);
        revolute wrist_2_joint about z, active, limits(-6.2831853, 6.2831853);
        translate(0.0, 0.0, 0.09465);
        revolute wrist_3_joint about y, active;
        frame(xyz = (0.0, 0.0823, 0.0), rpy = (0.0, 0.0, 1.570796325));
    }
}

#[test]
fn the_urdf_arm_is_the_arm_written_out() {
    let mut rng = Rng::new(1705);
    let (mut pose, mut jacobian, mut jacobian_dot) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..200 {
        let q = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        let q_dot = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let (read, written) = (
            Ur5::kinematics(&q, &q_dot, &()),
            Ur5Written::kinematics(&q, &q_dot, &()),
        );
        pose = pose
            .max((read.pose.position - written.pose.position).amax())
            .max((read.pose.rotation.matrix() - written.pose.rotation.matrix()).amax());
        jacobian = jacobian.max((read.jacobian - written.jacobian).amax());
        jacobian_dot = jacobian_dot.max((read.jacobian_dot - written.jacobian_dot).amax());
    }
    eprintln!("pose {pose:e}, J {jacobian:e}, J̇ {jacobian_dot:e}");
    assert!(pose < 1e-14 && jacobian < 1e-14 && jacobian_dot < 1e-14);
    assert_eq!(Ur5::JOINTS, Ur5Written::JOINTS);
}

kinematics::leg! {
    /// The R-P-R leg of `examples/robots/rpr.urdf`, planar.
    pub planar leg RprFromFile from urdf("examples/robots/rpr.urdf", base = "ground", tip = "platform") {
        active rho;
    }
}

kinematics::leg! {
    /// The same leg written out.
    pub planar leg RprWritten {
        translate(4.0, 0.0);
        revolute theta about z;
        prismatic rho along x, active, limits(0.2, 4.5);
        revolute psi about -z;
        translate(-1.0, 0.0);
        rotate(z, 0.4);
    }
}

#[test]
fn a_planar_chain_reads_as_the_planar_leg_written_out() {
    let mut rng = Rng::new(1702);
    for _ in 0..200 {
        let q = SVector::<f64, 3>::new(
            rng.uniform(-3.0, 3.0),
            rng.uniform(0.2, 4.5),
            rng.uniform(-3.0, 3.0),
        );
        let (read, written) = (RprFromFile::pose(&q, &()), RprWritten::pose(&q, &()));
        assert!(
            (read.x - written.x).abs() < 1e-14 && (read.y - written.y).abs() < 1e-14,
            "{q}"
        );
        assert!((read.phi - written.phi).abs() < 1e-14, "{q}");
        assert_eq!(
            RprFromFile::jacobian(&q, &()),
            RprWritten::jacobian(&q, &())
        );
    }
    assert_eq!(RprFromFile::JOINTS, RprWritten::JOINTS);
}
