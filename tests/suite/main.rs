//! The integration tests, in one crate so that each mechanism's code is
//! compiled once (from the `fixtures` crate, `tests/fixtures`). The tests
//! that must stand alone have crates of their own: the compile-fail cases
//! (`tests/ui`) and the allocation counter, which replaces the
//! global allocator (`tests/no_alloc.rs`). The examples check their own
//! output (`examples/*/tests.rs`).

mod common;

mod basin;
mod closed_form;
mod continuation;
mod control;
mod error_texts;
mod four_rrr;
mod frames;
mod inverse_actuators;
mod legs;
mod mechanism_examples;
mod mechanisms;
mod mjcf;
mod pose_tracker;
mod report;
mod serde;
mod singular;
mod six_rus;
mod snapshot_recipes;
mod task_space;
mod three_prs;
mod three_rpr;
mod tricept;
mod units;
mod urdf;
mod working_modes;
