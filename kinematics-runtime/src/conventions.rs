//! The conventions every function of the crate follows, on one page. The
//! functions' own docs link here rather than restate them.
//!
//! # Frames and units
//!
//! - Every pose and velocity is in the **base frame**, the frame the legs'
//!   declarations start in. Lengths are in whatever unit the declarations'
//!   constants and parameters are in (the examples use metres); angles are
//!   in **radians**.
//! - A prismatic joint's value is a length along its axis; a revolute
//!   joint's, an angle about its axis by the right-hand rule. Axes are unit
//!   vectors (the generator normalises them).
//!
//! # Poses and their rows
//!
//! - [`PlanarPose`](crate::PlanarPose) is `(x, y, φ)`: position in the base
//!   plane and the orientation `φ` about the base `z` axis. `φ` is not
//!   wrapped: it is the sum of the joint and constant angles along the
//!   leg, so that its derivative is exactly the third row of the Jacobian.
//! - [`SpatialPose`](crate::SpatialPose) is `(p, R)`: the end frame's origin
//!   and its rotation, both in the base frame (`R` maps end-frame vectors to
//!   base-frame ones). It converts to and from nalgebra's `Isometry3`, a
//!   unit quaternion, and a 4 × 4 homogeneous transform.
//! - The **rows** of a pose, as `closure:` and `task:` name them: planar
//!   `x, y, phi`; spatial `x, y, z, rx, ry, rz`. `rx, ry, rz` are **not
//!   Euler angles**: they are the components of the angular velocity (for
//!   rates) and of the rotation vector of a small rotation (for errors),
//!   about the base axes.
//!
//! # Differences of poses
//!
//! `a ⊖ b` ([`TaskPose::error`](crate::TaskPose::error),
//! [`Kinematics::pose_error`](crate::Kinematics::pose_error)) is planar
//! `(Δx, Δy, wrap(Δφ))` with the angle wrapped into `(−π, π]`, and spatial
//! `(p_a − p_b, log(R_a R_bᵀ))`, the rotation vector of the relative
//! rotation in the base frame. Control errors, the clamp and the loop
//! closure all use it.
//!
//! # Jacobians and their derivatives
//!
//! - A leg's `J_j(q)` maps joint rates to the end frame's velocity on the
//!   pose rows: planar `(ẋ, ẏ, φ̇)`; spatial `(ṗ; ω)`, the linear velocity of
//!   the end frame's origin over its angular velocity `ω`, both in the base
//!   frame (the "space" or "world-frame" angular velocity, not the body
//!   one).
//! - `∂J_j/∂q_k` ([`Leg::jacobian_partials`](crate::Leg::jacobian_partials))
//!   is the partial derivative of that matrix, entry by entry, and
//!   `J̇_j(q, q̇) = Σ_k ∂J_j/∂q_k q̇_k` its plain time derivative along `q̇`.
//! - The closed loop's `J_c` maps the actuator rates `q̇_a` to the platform's
//!   velocity on the **closure rows** (`ẋ = J_c q̇_a`, for the `q̇_a` that keep
//!   the loop closed), and `J̇_c(q, q̇_a)` is its plain time derivative along
//!   the motion (`ẍ = J_c q̈_a + J̇_c q̇_a`), not the paper's derivative "by
//!   the i-th driving joint"; `jacobian_partial(q_c, i, …)` is `J̇_c` along
//!   `q̇_a = e_i`. The control blocks use the **task rows** of them.
//! - Rotational rows are in radians and translational ones in lengths: a
//!   norm or pseudo-inverse across both means something only with the
//!   rotational rows scaled by a characteristic length
//!   ([`TaskWeights`](crate::control::TaskWeights)).
//!
//! # Joints, in order
//!
//! - `q_c` holds every joint, leg by leg in the order `mechanism!` lists the
//!   legs, each leg's in the order its declaration lists them.
//!   [`Mechanism::JOINTS`](crate::Mechanism::JOINTS) describes them.
//! - `q_a` holds the active ones and `q_p` the passive ones, each in `q_c`'s
//!   order ([`Mechanism::ACTIVE`](crate::Mechanism::ACTIVE),
//!   [`Mechanism::PASSIVE`](crate::Mechanism::PASSIVE)).
//! - Revolute joints returned by inverse kinematics are within `π` of their
//!   seed (or on the turn within their declared travel), never wound up.
//!   The passive revolute joints forward kinematics returns are within `π`
//!   of where its Newton solve started, and, warm or tracking (a
//!   [`Tracker`](crate::Tracker) too), of the last answer's: however far
//!   the iteration turned them, the same configuration on the nearest turn.
//!
//! # Working modes, assembly modes and travel
//!
//! - A leg's **working mode** (which way an elbow bends, that a strut's
//!   length is positive) is the sign of one joint's value (prismatic) or of
//!   its sine (revolute), declared with `branch(positive)` in `leg!` or per
//!   leg in `mechanism!` (`legs: Arm(b: negative), Arm(b: positive)`).
//!   Inverse kinematics returns the declared mode or says it could not
//!   ([`IkStatus::OtherBranch`](crate::IkStatus::OtherBranch)). A leg solved
//!   in closed form ([`closed_form`](crate::closed_form)) has every mode's
//!   solutions at hand: the declared one is taken, and of the ways a
//!   universal or spherical joint takes one direction, the one nearest the
//!   seed.
//! - The platform's **assembly mode** (which of the closure's solutions it
//!   is on for given actuators) is recorded by forward kinematics as the
//!   sign of `det B_p` ([`ForwardKinematics::branch`](crate::ForwardKinematics::branch)),
//!   which changes only through a Type II singularity; tracking forward
//!   kinematics reports a change, and forward kinematics from a pose guess
//!   answers in the guess's assembly mode.
//! - A joint's **travel**, `limits(lower, upper)` in `leg!`, is checked on
//!   the answers of inverse and forward kinematics
//!   ([`IkStatus::OutOfLimits`](crate::IkStatus::OutOfLimits),
//!   [`FkStatus::OutsideLimits`](crate::FkStatus::OutsideLimits)).
//!
//! # Outcomes and errors
//!
//! - A solve that ran returns its answer with a **status** (converged, did
//!   not converge, singular, inconsistent, another mode, outside the
//!   travel), with the numbers (residual, iterations, `σ_min`).
//! - A call that could not run returns a
//!   [`KinematicsError`](crate::KinematicsError): a non-finite input named
//!   (`q_a`, `q_p`, `q_c`, their rates, the target, or `params.leg.name`),
//!   a singularity with `σ_min` and the threshold, or an index out of
//!   range. Nothing panics, allocates or loops unboundedly.
//! - Thresholds default to `√ε` of the scalar type (1.5e-8 in `f64`,
//!   3.5e-4 in `f32`). Tolerances are relative to the values tested, so
//!   the same in metres and millimetres: Newton's corrections within
//!   `4 ε` (at least `2e-14`), a leg's own iteration within `100 ε`.
