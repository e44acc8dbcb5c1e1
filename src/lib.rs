//! Closed-form kinematics of parallel manipulators, generated at compile time.
//!
//! This facade is the one dependency a user adds. It re-exports the
//! [`leg!`] macro, which expands a declarative description of a serial leg
//! into specialised closed-form forward kinematics, Jacobian and Jacobian
//! derivatives, and the runtime those legs plug into ([`Leg`], the pose
//! types). Everything works without `std` (disable the default `std`
//! feature) and in `f32` as in `f64`.
//!
//! The `serde` feature (which works without `std` too) derives `Serialize`
//! and `Deserialize` on every value type: poses, `LegKinematics`, the
//! forward and inverse kinematics outcomes, `Differential`, the singularity
//! report, the control blocks' values, the options and the errors, and the
//! parameter structs `leg!` and `mechanism!` generate (a leg's by name, a
//! mechanism's as the list of its legs'). A vector
//! is written as the list of its entries and a matrix as the list of its
//! rows, as the math writes them (a rotation as its matrix's rows). The
//! types that name a joint or a mechanism (`Joint`, `OutsideLimits`,
//! `IkStatus`, the inverse kinematics outcomes, `Input`,
//! `KinematicsError`) hold the name as a `&'static str`, so they
//! deserialise from `'static` text only.
//!
//! # The leg language
//!
//! One `leg!` declares one leg *type*: a chain of elementary transforms from
//! the base to the platform, applied left to right, each in the frame the
//! previous ones leave.
//!
//! ```text
//! /// Docs, passed through to the generated type.
//! pub planar leg Name {          // `planar` (SE(2)) or `spatial` (SE(3)); any visibility
//!     param a, b;                // run-time geometry: fields of the `NameParams<T>` struct
//!     revolute q1 about z;       // a joint: name, axis; passive unless marked `active`
//!     prismatic d along x, active, branch(positive), limits(0.5, 2.5);
//!     translate(a, 0.5 * b);     // constant translation: 2 components planar, 3 spatial
//!     rotate(z, pi / 2);         // constant rotation about an axis by an angle
//!     frame(xyz = (0.1, 0, a), rpy = (0, pi / 2, 0)); // a rigid transform, as URDF writes it
//! }
//! ```
//!
//! - **Axes** are `x`, `y`, `z`, their negations `-x`, `-y`, `-z`, or a
//!   vector of numbers `(0, 0.6, 0.8)`, normalised at expansion (the zero
//!   vector is an error). A planar leg rotates only about `±z` and translates
//!   only in the plane.
//! - **Constants** are numbers (folded at expansion), `pi`, declared
//!   parameters, `+ - * /` (dividing by numbers only), unary `-`,
//!   parentheses, and `sin`, `cos`, `tan`, `sqrt` of numbers (`sin` and
//!   `cos` also of parameters). Numbers take no type suffix: the scalar type
//!   is the caller's.
//! - **Joint modifiers**, after the axis: `active` (else passive);
//!   `branch(positive)` or `branch(negative)`, the leg's working mode (the
//!   sign the joint's value, or a revolute joint's sine, keeps: which way an
//!   elbow bends, a strut's positive length), which inverse kinematics
//!   keeps to or reports; `limits(lower, upper)`, the joint's travel in
//!   numbers (radians or lengths), which both inverse and forward
//!   kinematics report. `mechanism!` can set a mode per leg, for one leg
//!   type bent two ways: `legs: Arm(b: negative), Arm(b: positive);`.
//! - **Frames**: `frame(xyz = (x, y, z), rpy = (roll, pitch, yaw))` is the
//!   translation then the rotation `R_z(yaw) R_y(pitch) R_x(roll)` (roll,
//!   pitch and yaw about the fixed axes, as URDF writes an origin);
//!   `quat = (w, x, y, z)`, numbers, instead of `rpy`. Literal angles fold
//!   at expansion: a constant frame costs no trigonometry at run time. A
//!   planar leg's frame lies in the plane and turns about `z`.
//! - **Names** of joints and parameters are distinct; the generated code
//!   reserves `q`, `q_dot`, `params`, `zero`, `one`, `pi`, `T`, `t0…`,
//!   `k0…`, and names starting `sin_`, `cos_` or `_`, or ending `_dot`.
//! - `#[kinematics(crate = path)]` on the declaration names the crate the
//!   generated code refers to, when it is used without this facade.
//!
//! Mistakes are compile errors at the offending token; every semantic
//! mistake of a declaration is reported in the same build.
//!
//! ## A leg from a URDF file
//!
//! ```ignore
//! kinematics::leg! {
//!     pub spatial leg Arm from urdf("robots/arm.urdf", base = "base_link", tip = "tool0") {
//!         active shoulder_pan_joint, elbow_joint;
//!     }
//! }
//! ```
//!
//! reads the chain of joints from the link `base` to the link `tip` of the
//! file (the path relative to the crate's manifest directory; the build
//! reruns when the file changes) and declares it as if it had been typed:
//!
//! - each joint's `<origin xyz rpy>` is a `frame(…)`, folded into
//!   constants;
//! - `revolute` and `continuous` joints are `revolute` about the joint's
//!   `<axis>`, `prismatic` joints `prismatic` along it, with the joint's
//!   name, and `fixed` joints are their origin alone;
//! - a `revolute` or `prismatic` joint's `<limit lower upper>` is its
//!   `limits(…)`;
//! - the body says which joints are active (`active a, b;`), every other
//!   joint is passive.
//!
//! A `planar` leg may be read from a chain that stays in the plane: its
//! origins turn about `z` only (an offset along `z`, the plane's normal, is
//! left out), its revolute joints turn about `z` and its prismatic joints
//! slide in `x` and `y`. A chain that does not is refused, naming the
//! joint. So are a missing link, links no chain joins, a `mimic` joint, and
//! a `floating` or `planar` joint on the chain. Each error points at the
//! path and names the file, the element and its line.
//!
//! ## A mechanism from an MJCF file
//!
//! ```ignore
//! kinematics::mechanism! {
//!     pub spatial mechanism Stewart from mjcf("robots/stewart.xml") {
//!         task: x, y, z, rx, ry, rz;
//!     }
//! }
//! ```
//!
//! reads a whole mechanism from a MuJoCo file, whose closed loops are
//! `<equality>` constraints between bodies of its tree (docs/math.md, "A
//! mechanism from a body tree and its constraints"):
//!
//! - the platform is the body every `<connect>` and `<weld>` involves (or
//!   `platform = "body"`), the legs are the tree's paths from the world (or
//!   `base = "body"`) to the bodies constrained to it, and to the platform
//!   itself when it hangs from the base by joints rather than floats on a
//!   free joint;
//! - each leg is declared as `leg!` would declare it, named after its last
//!   body (`StewartPiston0` for the body `piston0`), with its joints' names:
//!   hinges are `revolute`, slides `prismatic`, a `ball` three revolute
//!   joints `name_x`, `name_y`, `name_z`; a joint's `range` is its
//!   `limits(…)`, its `ref` the value at which the body is where the file
//!   draws it; `<default>` classes, `childclass`, `<frame>`s, sites, every
//!   orientation attribute and `<compiler angle eulerseq autolimits>` are
//!   read;
//! - the loops close on the whole pose, each `connect` adding a spherical
//!   joint (`name_x`, `name_y`, `name_z`, after the constraint's name, else
//!   `connect`), unless every constraint is a `connect` at one point of the
//!   platform: then on that point's position (a five-bar's `x, y`);
//! - a `planar` mechanism lies in the `x`-`y` plane, its hinges about `z`;
//!   or, as MuJoCo models often do, in the `x`-`z` plane, every hinge about
//!   `y`, read with the file's `(x, z)` as its `(x, y)` and `φ` from `x`
//!   towards `z`; or in the `y`-`z` plane, every hinge about `x`, its
//!   `(y, z)` as `(x, y)`;
//! - the joints an `<actuator>` drives are active, every other passive;
//! - `Stewart::HOME` and `Stewart::home()` are the joints where the file
//!   draws the mechanism (MuJoCo's `qpos0`), a seed for inverse kinematics;
//!   the parameters are none (`StewartParams::default()`).
//!
//! The body holds only the task rows. Each error points at the path and
//! names the file, the element and its line: a missing body, a constrained
//! body not below the base, loops that do not close on one body (or no
//! loop), a free joint on a leg, a joint on two legs, a chain declared
//! `planar` that leaves the plane, an actuator that drives a tendon or no
//! joint of a leg, a joint coupling, `<include>`.
//!
//! # What a declaration expands to
//!
//! For `pub planar leg Rpr { … }` with `n` joints and `m` task rows (3
//! planar, 6 spatial): a unit struct `Rpr`, a `RprParams<T>` struct when the
//! leg has parameters (else the functions take `&()`), and, generic over
//! `T: RealField + Copy`:
//!
//! | function | returns |
//! |---|---|
//! | `Rpr::pose(&q, &params)` | [`PlanarPose`] `(x, y, φ)` or [`SpatialPose`] `(p, R)` |
//! | `Rpr::jacobian(&q, &params)` | `SMatrix<T, m, n>`: planar `∂(x, y, φ)/∂q`; spatial `∂p/∂q` over world-frame angular velocity columns |
//! | `Rpr::jacobian_partials(&q, &params)` | `[SMatrix<T, m, n>; n]`, `∂J/∂q_k` |
//! | `Rpr::jacobian_dot(&q, &q_dot, &params)` | `J̇ = Σ_k ∂J/∂q_k q̇_k` |
//! | `Rpr::kinematics(&q, &q_dot, &params)` | [`LegKinematics`]: pose, `J` and `J̇` sharing every subexpression |
//! | `Rpr::pose_and_jacobian(&q, &params)` | pose and `J` sharing every subexpression |
//! | `Rpr::angles(&q, &params)` | the angle at each revolute joint whose sine and cosine the functions take: the joint's own value in space, the frame's absolute angle (`θ + ψ`) in the plane |
//! | `Rpr::pose_and_jacobian_with(&q, &trig, &params)`, `Rpr::jacobian_dot_with(&q, &trig, &q_dot, &params)` | the same, bit for bit, with those angles' sines and cosines given ([`JointTrig`], `Leg::trig(&q, &params)`): no `sin_cos` called, so that the functions evaluated at one configuration share them |
//!
//! The same functions implement [`Leg<m, n>`](Leg), so code can be generic
//! over legs. Each function's rustdoc shows its closed form and operation
//! counts, and `Rpr::SOURCE` holds the whole generated code, formatted
//! (`cargo run --example inspect` prints it for the paper's leg).
//!
//! # Mechanisms
//!
//! `mechanism!` puts legs on one platform:
//!
//! ```text
//! pub planar mechanism ThreeRpr {   // `planar` or `spatial`, as its legs
//!     legs: Rpr, Rpr, Rpr;          // any leg types, in `q_c` order
//!     closure: x, y, phi;           // optional: the rows the legs meet on (default: the task's)
//!     task: x, y, phi;              // the rows the controller commands: planar x, y, phi;
//! }                                 // spatial x, y, z, rx, ry, rz
//! ```
//!
//! It generates the unit struct `ThreeRpr`, a `ThreeRprParams<T>` tuple of
//! each leg's parameters, the sizes as constants (`N_JOINTS`, `N_ACTIVE`,
//! `N_PASSIVE`, `CLOSURE_ROWS`, `CLOSURE_EQUATIONS`, `TASK_ROWS`, all computed by the compiler
//! from the legs' own constants, so no heap is ever needed), the types sized
//! for it, and its [`Mechanism`] description. Every mechanism has the
//! closed-loop kinematics of [`Kinematics`] (`use kinematics::Kinematics;`
//! or `use kinematics::prelude::*;` to call them):
//!
//! | function | what |
//! |---|---|
//! | `forward_kinematics(q_a, q_p, params, options)` | `F_c`: Newton on the closure from a passive guess, typed [`FkStatus`] |
//! | `forward_kinematics_warm(q_a, previous_q_c, dqp_dqa, …)` | the same from the predictor `q_p + (∂q_p/∂q_a) Δq_a` |
//! | `forward_kinematics_tracking(q_a, previous, dqp_dqa, …)` | warm, and reports `AssemblyModeChanged` when the sign of `det B_p` (the branch signature) flips |
//! | `differential(q_c, q_a_dot, params, threshold)` | `∂q_p/∂q_a`, `J_c`, `J̇_c` from one block-structured QR of `B_p` |
//! | `jacobian_partial(q_c, i, …)` | `∂J_c/∂q_a,i` |
//! | `inverse_kinematics(target, seed, params, options)` | each leg solved for the pose, typed [`IkStatus`] |
//! | `singularities(q_c, params)` | `σ_min` and condition of `B_p` (Type II) and of the worst leg Jacobian (Type I) |
//! | `closure(q_c, params)` | the residual `r` and `B` split into `B_a`, `B_p` (and `W_a`, `W_p`); `closure_matrix` puts `B` together |
//! | `closure_rates(q_c, q_c_dot, dq_c, params)` | `Ḃ Q` and `Ẇ Q` for `Q = ∂q_c/∂q_a`, from the legs' `J̇` |
//! | `compose`, `active`, `passive` | `q_c` from `q_a` and `q_p`, and back |
//!
//! The sized types are named after the mechanism: for `ThreeRpr`,
//!
//! | alias | is |
//! |---|---|
//! | `ThreeRprJoints<T>`, `ThreeRprActiveJoints<T>`, `ThreeRprPassiveJoints<T>` | `q_c`, `q_a`, `q_p` |
//! | `ThreeRprTaskVector<T>` | a vector on the task rows (`ẋ`, `Δx`) |
//! | `ThreeRprClosure<T>`, `ThreeRprDifferential<T>` | the closure; `∂q_p/∂q_a`, `J_c`, `J̇_c` |
//! | `ThreeRprForwardKinematics<T>`, `ThreeRprInverseKinematics<T>` | the solvers' answers |
//! | `ThreeRprJointState<T>`, `ThreeRprReference<T>`, `ThreeRprControlOptions<T>` | the control loop's inputs |
//! | `ThreeRprForwardBlock<T>`, `ThreeRprControlStep<T>`, `ThreeRprTracker<T>` | N1's output, a control step's, N1 across cycles |
//!
//! Code generic over mechanisms names the sizes as const generics
//! (`M: Kinematics<K, NC, NA, NP, R>`); the compiler infers them from the
//! mechanism (`report::<ThreeRpr, _, _, _, _, _>(…)`, or from a value of it).
//!
//! For a control loop, [`Control`] adds the blocks of the paper's Figures 2
//! and 3 (N1, N2, the clamp, the control step, the torque mapping), and
//! [`Tracker`] runs N1 cycle after cycle, each warm-started from the last,
//! with its workspace kept in place.
//!
//! The active and passive joints are index maps ([`Mechanism::ACTIVE`],
//! [`Mechanism::PASSIVE`]); `selection_active`/`selection_passive` build
//! `S_a`/`S_p` as matrices for inspection. A mechanism whose closure leaves
//! passive joints undetermined, or whose degrees of freedom do not cover its
//! task rows, is a compile error at the declaration that says the numbers;
//! closure rows outside the task are the platform's parasitic motion, which
//! forward kinematics and `J_c` report and the control step leaves to the
//! legs.
//!
//! # Examples
//!
//! The R-P-R leg of a 3-RPR robot, at the paper's Table 1:
//!
//! ```
//! kinematics::leg! {
//!     /// The R-P-R leg of a 3-RPR planar parallel robot.
//!     pub planar leg Rpr {
//!         param bx, by, a, b, c;
//!         translate(bx, by);
//!         revolute theta about z;
//!         translate(a, 0.0);
//!         prismatic rho along x, active;
//!         translate(b, 0.0);
//!         revolute psi about z;
//!         translate(c, 0.0);
//!     }
//! }
//!
//! let params = RprParams { bx: 0.0, by: 0.0, a: 0.5, b: 0.5, c: 1.0 };
//! let q = nalgebra::Vector3::new(core::f64::consts::FRAC_PI_3, 1.0, 0.0);
//! let pose = Rpr::pose(&q, &params);
//! assert!((pose.x - 1.5).abs() < 1e-12);
//! assert!((pose.y - 2.598076211353316).abs() < 1e-12);
//! // ∂x/∂ρ = cos θ
//! assert!((Rpr::jacobian(&q, &params)[(0, 1)] - 0.5).abs() < 1e-12);
//! ```
//!
//! A spatial leg with a universal, a prismatic and a spherical joint (the
//! U-P-S leg of a Stewart-Gough platform), in `f32`:
//!
//! ```
//! kinematics::leg! {
//!     pub spatial leg Ups {
//!         param bx, by, px, py;
//!         translate(bx, by, 0);
//!         revolute u1 about x;
//!         revolute u2 about y;
//!         prismatic d along z, active;
//!         revolute s1 about x;
//!         revolute s2 about y;
//!         revolute s3 about z;
//!         translate(-px, -py, 0);
//!     }
//! }
//!
//! let params = UpsParams { bx: 1.0f32, by: 0.0, px: 0.2, py: 0.0 };
//! let q = nalgebra::Vector6::new(0.0, 0.0, 0.8, 0.0, 0.0, 0.0);
//! let pose = Ups::pose(&q, &params);
//! assert!((pose.position - nalgebra::Vector3::new(0.8, 0.0, 0.8)).norm() < 1e-6);
//! let j = Ups::jacobian(&q, &params);
//! assert_eq!(j.column(2).as_slice(), &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]); // ∂p/∂d = z
//! ```
//!
//! A five-bar: two arms closing on the position of their common joint.
//!
//! ```
//! use kinematics::{DifferentialOptions, FkOptions, FkStatus, IkOptions, Kinematics, PlanarPose};
//!
//! kinematics::leg! {
//!     planar leg Arm {
//!         param shoulder;
//!         translate(shoulder, 0.0);
//!         revolute a about z, active;
//!         translate(1.0, 0.0);
//!         revolute b about z;
//!         translate(1.0, 0.0);
//!     }
//! }
//!
//! kinematics::mechanism! {
//!     planar mechanism FiveBar {
//!         legs: Arm(b: negative), Arm(b: positive); // elbows out
//!         task: x, y;
//!     }
//! }
//!
//! # fn main() -> Result<(), kinematics::KinematicsError<f64>> {
//! let params = FiveBarParams(ArmParams { shoulder: -0.5 }, ArmParams { shoulder: 0.5 });
//! let target = PlanarPose::new(0.0f64, 1.5, 0.0);
//! let ik = FiveBar::inverse_kinematics(&target, &nalgebra::Vector4::zeros(), &params, &IkOptions::default())?;
//! // The shoulders' angles, and roughly where the platform is:
//! let guess = PlanarPose::new(0.1, 1.4, 0.0);
//! let fk = FiveBar::forward_kinematics_from_pose(&ik.q_a, &guess, &params, &FkOptions::default())?;
//! assert_eq!(fk.status, FkStatus::Converged);
//! assert!((fk.pose.y - 1.5).abs() < 1e-10);
//! let d = FiveBar::differential(&fk.q_c, None, &params, &DifferentialOptions::default())?;
//! assert_eq!(d.jacobian.shape(), (2, 2)); // J_c: (ẋ, ẏ) from the two shoulders
//! # Ok(())
//! # }
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]

pub use kinematics_macros::{leg, mechanism};
pub use kinematics_runtime::*;
