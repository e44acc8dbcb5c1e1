//! Closed-form kinematics of parallel manipulators, generated at compile time.
//!
//! This facade is the one dependency a user adds. It re-exports the
//! [`leg!`] macro, which expands a declarative description of a serial leg
//! into specialised closed-form forward kinematics, Jacobian and Jacobian
//! derivatives, and the runtime those legs plug into.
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
//! ```
#![cfg_attr(not(feature = "std"), no_std)]

pub use kinematics_macros::leg;
pub use kinematics_runtime::*;
