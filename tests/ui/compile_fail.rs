//! Compile-fail cases of `leg!` and `mechanism!`: one mistake per file,
//! grouped by topic in the folders beside this file, each `.stderr`
//! pointing at the offending token. A crate of its own, so that trybuild
//! builds the cases against the facade alone.
//!
//! The expected output depends on the compiler's diagnostics, so the
//! toolchain is pinned in `rust-toolchain.toml`. After a deliberate change,
//! regenerate with `TRYBUILD=overwrite cargo test -p compile-fail`.
//!
//! The cases under `tests/ui/urdf/` read `tests/ui/urdf/arm.urdf`, those
//! under `tests/ui/mjcf/` the small MJCF files beside them. trybuild
//! builds each case from `target/tests/trybuild/compile-fail/`, which is
//! their crate's manifest directory, so their paths climb four levels back
//! to the repository (the default target directory).

#[test]
fn every_mistake_is_a_compile_error_at_its_token() {
    let t = trybuild::TestCases::new();
    t.compile_fail("*/*.rs");
}
