//! Compile-fail cases of `leg!`: one mistake per file, grouped by topic under
//! `tests/ui/`, each `.stderr` pointing at the offending token.
//!
//! The expected output depends on the compiler's diagnostics, so the
//! toolchain is pinned in `rust-toolchain.toml`. After a deliberate change,
//! regenerate with `TRYBUILD=overwrite cargo test --test compile_fail`.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*/*.rs");
}
