//! Compile-fail cases of `leg!` and `mechanism!`: one mistake per file,
//! grouped by topic under `tests/ui/`, each `.stderr` pointing at the
//! offending token.
//!
//! The expected output depends on the compiler's diagnostics, so the
//! toolchain is pinned in `rust-toolchain.toml`. After a deliberate change,
//! regenerate with `TRYBUILD=overwrite cargo test --test compile_fail`.
//!
//! The cases under `tests/ui/urdf/` read `tests/ui/urdf/arm.urdf`, those
//! under `tests/ui/mjcf/` the small MJCF files beside them. trybuild
//! builds each case from `target/tests/trybuild/kinematics/`, which is
//! their crate's manifest directory, so their paths climb four levels back
//! to the repository (the default target directory).

#[test]
fn every_mistake_is_a_compile_error_at_its_token() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*/*.rs");
}
