//! The expression graph: a hash-consed arena of scalar expressions in the
//! joint values, their rates and the run-time parameters.
//!
//! Nodes live in a `Vec` with children before parents ([`graph`]); building
//! a node that exists returns the existing one, so common subexpressions are
//! shared as they are built, across every function of a leg. Construction
//! folds constants and applies the simplifications that matter (`0·x`, `1·x`,
//! `x + 0`, `x − x`, `−(−x)`). [`diff`] differentiates symbolically;
//! [`print`](mod@print) renders math for the generated docs. This layer knows nothing
//! of kinematics or of Rust syntax.

pub(crate) mod diff;
pub(crate) mod graph;
pub(crate) mod print;

pub(crate) use graph::{ExprId, Graph, Node};
