//! In-process expansion tests: snapshots of the formatted output of the
//! reference legs, determinism, and the simplifier.

mod graph;
#[path = "legs.rs"]
mod legs;

use legs::{paper_rpr, ups, ur5};

use quote::quote;

use crate::expand::source;

fn expand(tokens: proc_macro2::TokenStream) -> String {
    match source(tokens) {
        Ok(s) => s,
        Err(e) => panic!("expansion failed: {e}"),
    }
}

#[test]
fn snapshot_paper_rpr() {
    insta::assert_snapshot!("paper_rpr", expand(paper_rpr()));
}

#[test]
fn snapshot_ups() {
    insta::assert_snapshot!("ups", expand(ups()));
}

#[test]
fn snapshot_ur5() {
    insta::assert_snapshot!("ur5", expand(ur5()));
}

#[test]
fn expansion_is_deterministic() {
    for leg in [paper_rpr(), ups(), ur5()] {
        assert_eq!(expand(leg.clone()), expand(leg));
    }
}

#[test]
fn one_sin_cos_per_joint_angle() {
    let ur5 = expand(ur5());
    let functions: Vec<&str> = ur5.split("pub fn ").skip(1).collect();
    // pose, jacobian, jacobian_partials, jacobian_dot, pose_and_jacobian,
    // angles, the two `_with` functions, kinematics.
    assert_eq!(functions.len(), 9);
    for f in &functions {
        if f.split('<')
            .next()
            .is_some_and(|name| name.ends_with("_with"))
        {
            // The sines and cosines come in `trig`.
            assert!(!f.contains("sin_cos("), "{}", &f[..30]);
            assert!(f.contains("trig.sin.data.0") && f.contains("trig.cos.data.0"));
            continue;
        }
        for q in 1..=6 {
            let calls = f.matches(&format!("sin_cos(q{q})")).count();
            assert!(
                calls <= 1,
                "q{q} has {calls} sin_cos calls in `{}`",
                &f[..20]
            );
        }
        assert!(!f.contains(".sin()") && !f.contains(".cos()"));
    }
    // The pose depends on every joint, each through one `sin_cos`.
    for q in 1..=6 {
        assert_eq!(functions[0].matches(&format!("sin_cos(q{q})")).count(), 1);
    }
}

#[test]
fn a_literal_frame_costs_no_trigonometry_at_run_time() {
    // The frame's rotations fold into numbers at expansion: the pose takes
    // one `sin_cos`, the crank's, and no other sine or cosine.
    let leg: proc_macro2::TokenStream = quote::quote! {
        spatial leg Motor {
            frame(xyz = (0.1, -0.2, 0.3), rpy = (0.4, -0.5, 0.6));
            revolute crank about z, active;
            translate(0.25, 0.0, 0.0);
        }
    };
    let code = expand(leg);
    let pose = code.split("pub fn ").nth(1).unwrap_or_default();
    assert!(pose.starts_with("pose"), "{}", &pose[..20]);
    assert_eq!(pose.matches("sin_cos(crank)").count(), 1);
    assert!(!pose.contains(".sin()") && !pose.contains(".cos()"));
}

#[test]
fn semantic_errors_are_reported_together() {
    let err = source(quote! {
        planar leg Bad {
            param a, a;
            revolute q about x;
            prismatic d along (0, 0, 0);
            revolute q about z;
            translate(b, 0);
        }
    })
    .err()
    .unwrap_or_default();
    for needle in [
        "parameter `a` is declared twice",
        "rotates only about `z`",
        "the zero vector is not an axis",
        "joint `q` is declared twice",
        "undeclared parameter `b`",
        "parameter `a` is declared but never used",
    ] {
        assert!(err.contains(needle), "missing `{needle}` in: {err}");
    }
}

/// Sharing across a function against a naive expansion of the same
/// expressions (every use of a subexpression recomputed, every `sin` and
/// `cos` its own call), counting a trigonometric call as one operation. The
/// six-joint legs must come to a third or less; the small planar leg has
/// little to share and is only required not to lose.
#[test]
fn sharing_cuts_the_operation_count() {
    for (leg, tokens, ratio) in [
        ("paper R-P-R", paper_rpr(), 1),
        ("U-P-S", ups(), 3),
        ("UR5", ur5(), 3),
    ] {
        let counts = crate::leg_op_counts(tokens).unwrap_or_default();
        assert_eq!(counts.len(), 9);
        for (function, generated, naive) in counts {
            let (g, n) = (
                generated.arithmetic() + generated.sin_cos,
                naive.arithmetic() + naive.sin_cos,
            );
            let ratio_text = if g == 0 {
                "-".to_string()
            } else {
                format!("{:.1}", n as f64 / g as f64)
            };
            println!(
                "{leg:12} {function:18} generated {g:5} ({} sin_cos), naive {n:6} ({} sin/cos), ratio {ratio_text}",
                generated.sin_cos, naive.sin_cos,
            );
            assert!(
                ratio * g <= n,
                "{leg} {function}: {generated:?} vs {naive:?}"
            );
        }
    }
}
