// The benchmarked legs, each declared for the generator and described as a
// list of elementary transforms for the run-time evaluators (the plain
// chain evaluator and the `k` crate).

use core::f64::consts::FRAC_PI_2;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

kinematics_macros::leg! {
    /// The paper's R-P-R leg, base at the origin.
    #[kinematics(crate = kinematics_runtime)]
    pub planar leg Rpr {
        revolute theta about z;
        translate(0.5, 0.0);
        prismatic rho along x, active;
        translate(0.5, 0.0);
        revolute psi about z;
        translate(1.0, 0.0);
    }
}

kinematics_macros::leg! {
    /// A U-P-S leg of a Stewart-Gough platform.
    #[kinematics(crate = kinematics_runtime)]
    pub spatial leg Ups {
        translate(0.8, -0.3, 0.05);
        revolute u1 about x;
        revolute u2 about y;
        prismatic d along z, active;
        revolute s1 about x;
        revolute s2 about y;
        revolute s3 about z;
        translate(-0.25, -0.1, 0.02);
    }
}

// The UR5 arm of the tests, declared once for both.
pub use fixtures::reference_legs::Ur5;

#[derive(Clone, Copy)]
pub enum Elem {
    Translate([f64; 3]),
    Rotate([f64; 3], f64),
    Revolute([f64; 3]),
    Prismatic([f64; 3]),
}

use Elem::*;

const X: [f64; 3] = [1.0, 0.0, 0.0];
const Y: [f64; 3] = [0.0, 1.0, 0.0];
const Z: [f64; 3] = [0.0, 0.0, 1.0];

pub fn rpr() -> Vec<Elem> {
    vec![
        Revolute(Z),
        Translate([0.5, 0.0, 0.0]),
        Prismatic(X),
        Translate([0.5, 0.0, 0.0]),
        Revolute(Z),
        Translate([1.0, 0.0, 0.0]),
    ]
}

pub fn ups() -> Vec<Elem> {
    vec![
        Translate([0.8, -0.3, 0.05]),
        Revolute(X),
        Revolute(Y),
        Prismatic(Z),
        Revolute(X),
        Revolute(Y),
        Revolute(Z),
        Translate([-0.25, -0.1, 0.02]),
    ]
}

pub fn ur5() -> Vec<Elem> {
    vec![
        Revolute(Z),
        Translate([0.0, 0.0, 0.089159]),
        Rotate(X, FRAC_PI_2),
        Revolute(Z),
        Translate([-0.425, 0.0, 0.0]),
        Revolute(Z),
        Translate([-0.39225, 0.0, 0.0]),
        Revolute(Z),
        Translate([0.0, 0.0, 0.10915]),
        Rotate(X, FRAC_PI_2),
        Revolute(Z),
        Translate([0.0, 0.0, 0.09465]),
        Rotate(X, -FRAC_PI_2),
        Revolute(Z),
        Translate([0.0, 0.0, 0.0823]),
    ]
}

/// The plain run-time evaluator: transforms multiplied joint by joint, the
/// geometric Jacobian from the joint axes and positions. Writes into `out`
/// (6 × n, column-major) and returns the end pose.
pub fn chain_eval(chain: &[Elem], q: &[f64], jacobian: &mut [[f64; 6]]) -> Isometry3<f64> {
    let mut t = Isometry3::identity();
    let mut joints = q.iter();
    let mut axes = [(Vector3::zeros(), Vector3::zeros(), false); 8];
    let mut n = 0;
    for e in chain {
        match *e {
            Translate(v) => t *= Translation3::from(Vector3::from(v)),
            Rotate(a, angle) => {
                t *= UnitQuaternion::from_axis_angle(&Unit::new_unchecked(Vector3::from(a)), angle)
            }
            Revolute(a) => {
                let axis = t.rotation * Vector3::from(a);
                axes[n] = (axis, t.translation.vector, true);
                n += 1;
                let angle = joints.next().copied().unwrap_or(0.0);
                t *= UnitQuaternion::from_axis_angle(&Unit::new_unchecked(Vector3::from(a)), angle);
            }
            Prismatic(a) => {
                let axis = t.rotation * Vector3::from(a);
                axes[n] = (axis, t.translation.vector, false);
                n += 1;
                t *= Translation3::from(Vector3::from(a) * joints.next().copied().unwrap_or(0.0));
            }
        }
    }
    let end = t.translation.vector;
    for (col, (axis, at, revolute)) in jacobian.iter_mut().zip(&axes[..n]) {
        let (v, w) = if *revolute {
            (axis.cross(&(end - at)), *axis)
        } else {
            (*axis, Vector3::zeros())
        };
        *col = [v.x, v.y, v.z, w.x, w.y, w.z];
    }
    t
}

/// The same chain as a `k` serial chain: each joint's origin is the
/// constant transform before it; a fixed joint carries what follows the last.
pub fn k_chain(chain: &[Elem]) -> k::SerialChain<f64> {
    use k::nalgebra as kn;
    let mut nodes: Vec<k::Node<f64>> = Vec::new();
    let mut origin = kn::Isometry3::identity();
    let to_k = |v: [f64; 3]| kn::Vector3::new(v[0], v[1], v[2]);
    for (i, e) in chain.iter().enumerate() {
        let joint_type = match *e {
            Translate(v) => {
                origin *= kn::Translation3::from(to_k(v));
                continue;
            }
            Rotate(a, angle) => {
                origin *=
                    kn::UnitQuaternion::from_axis_angle(&kn::Unit::new_normalize(to_k(a)), angle);
                continue;
            }
            Revolute(a) => k::JointType::Rotational {
                axis: kn::Unit::new_normalize(to_k(a)),
            },
            Prismatic(a) => k::JointType::Linear {
                axis: kn::Unit::new_normalize(to_k(a)),
            },
        };
        let node: k::Node<f64> = k::NodeBuilder::new()
            .name(&format!("j{i}"))
            .translation(kn::Translation3::from(origin.translation.vector))
            .rotation(origin.rotation)
            .joint_type(joint_type)
            .into_node();
        origin = kn::Isometry3::identity();
        nodes.push(node);
    }
    let tool: k::Node<f64> = k::NodeBuilder::new()
        .name("tool")
        .translation(kn::Translation3::from(origin.translation.vector))
        .rotation(origin.rotation)
        .joint_type(k::JointType::Fixed)
        .into_node();
    nodes.push(tool);
    for pair in nodes.windows(2) {
        pair[1].set_parent(&pair[0]);
    }
    k::SerialChain::new_unchecked(k::Chain::from_nodes(nodes))
}

/// `k`'s forward kinematics and Jacobian at `q`.
pub fn k_eval(
    chain: &k::SerialChain<f64>,
    q: &[f64],
) -> (k::nalgebra::Isometry3<f64>, k::nalgebra::DMatrix<f64>) {
    chain.set_joint_positions_unchecked(q);
    chain.update_transforms();
    (chain.end_transform(), k::jacobian(chain))
}
