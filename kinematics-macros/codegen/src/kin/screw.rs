//! `J̇` and every `∂J/∂q_k` from the columns of `J` itself, by the
//! identities of a serial chain, with no differentiation of expressions.
//!
//! Column `i` of `J` is `[ω_i × r_i; ω_i]` for a revolute joint (`ω_i` its
//! world axis, `r_i = p − o_i` from the joint to the end point) and
//! `[a_i; 0]` for a prismatic one (`a_i` its world direction); `ω_i` and
//! `a_i` are fixed in the link before joint `i`. A joint `k < i` turns that
//! link, and `ω_i`, `a_i` and `r_i` with it:
//! `∂J_i/∂q_k = [ω_k × J_i,lin; ω_k × ω_i]` when `k` is revolute (for
//! `ω_i × r_i` by the Jacobi identity), `0` when it slides. A joint `k ≥ i`
//! moves `p` alone: `∂J_i/∂q_k = [ω_i × J_k,lin; 0]` for a revolute `i`,
//! `0` for a prismatic one. Summed along the rates, with
//! `Ω_i = Σ_{k<i} ω_k q̇_k` (the angular velocity of the link before joint
//! `i`) and `V_i = Σ_{k≥i} J_k,lin q̇_k`:
//!
//! ```text
//! J̇_i = [Ω_i × J_i,lin + ω_i × V_i; Ω_i × ω_i]   (revolute)
//! J̇_i = [Ω_i × a_i; 0]                           (prismatic)
//! ```
//!
//! A planar column `[v_x, v_y, ω]` is the spatial one with `v_z = 0` and
//! `ω` about `z`; the graph folds the zero terms away.

use crate::expr::{ExprId, Graph};

type Vec3 = [ExprId; 3];

/// `J̇` (column-major, like `jacobian`) and each `∂J/∂q_k`, for a Jacobian
/// of `rows` rows (3 planar, 6 spatial) whose joint `k` is revolute when
/// `revolute[k]`.
pub(super) fn rates(
    g: &mut Graph,
    jacobian: &[ExprId],
    rows: usize,
    revolute: &[bool],
) -> (Vec<ExprId>, Vec<Vec<ExprId>>) {
    debug_assert!(
        (rows == 3 || rows == 6) && jacobian.len() == rows * revolute.len(),
        "J of {} entries for {rows} rows and {} joints",
        jacobian.len(),
        revolute.len()
    );
    let columns: Vec<Column> = (0..revolute.len())
        .map(|i| Column::of(g, &jacobian[rows * i..rows * (i + 1)], revolute[i]))
        .collect();
    let zero = g.zero();
    let mut v_from = vec![[zero; 3]; columns.len() + 1];
    for (k, column) in columns.iter().enumerate().rev() {
        let rate = g.rate(k);
        let v = scale(g, column.linear, rate);
        v_from[k] = add(g, v_from[k + 1], v);
    }
    let mut omega = [zero; 3];
    let mut jacobian_dot = Vec::with_capacity(jacobian.len());
    for (i, column) in columns.iter().enumerate() {
        let linear = cross(g, omega, column.linear);
        let (linear, angular) = match column.angular {
            Some(w) => {
                let turned = cross(g, w, v_from[i]);
                let linear = add(g, linear, turned);
                let angular = cross(g, omega, w);
                let rate = g.rate(i);
                let step = scale(g, w, rate);
                omega = add(g, omega, step);
                (linear, angular)
            }
            None => (linear, [zero; 3]),
        };
        push(&mut jacobian_dot, rows, linear, angular);
    }
    let partials = (0..columns.len())
        .map(|k| {
            let mut d = Vec::with_capacity(jacobian.len());
            for (i, column) in columns.iter().enumerate() {
                let (linear, angular) = match (columns[k].angular, column.angular) {
                    (Some(wk), wi) if k < i => {
                        let linear = cross(g, wk, column.linear);
                        let angular = match wi {
                            Some(wi) => cross(g, wk, wi),
                            None => [zero; 3],
                        };
                        (linear, angular)
                    }
                    (_, Some(wi)) if k >= i => (cross(g, wi, columns[k].linear), [zero; 3]),
                    _ => ([zero; 3], [zero; 3]),
                };
                push(&mut d, rows, linear, angular);
            }
            d
        })
        .collect();
    (jacobian_dot, partials)
}

/// One column of `J` as spatial vectors.
struct Column {
    linear: Vec3,
    /// `None` for a prismatic joint (whose angular part is zero).
    angular: Option<Vec3>,
}

impl Column {
    fn of(g: &mut Graph, entries: &[ExprId], revolute: bool) -> Column {
        let zero = g.zero();
        let (linear, angular) = match *entries {
            [vx, vy, w] => ([vx, vy, zero], [zero, zero, w]),
            [vx, vy, vz, wx, wy, wz] => ([vx, vy, vz], [wx, wy, wz]),
            // The caller slices J by its rows, 3 or 6: never reached.
            _ => {
                debug_assert!(false, "a column of {} entries", entries.len());
                ([zero; 3], [zero; 3])
            }
        };
        Column {
            linear,
            angular: revolute.then_some(angular),
        }
    }
}

/// Appends a column of `rows` entries: planar `[v_x, v_y, ω_z]`, spatial `[v; ω]`.
fn push(out: &mut Vec<ExprId>, rows: usize, linear: Vec3, angular: Vec3) {
    debug_assert!(rows == 3 || rows == 6, "{rows} rows");
    match rows {
        3 => out.extend([linear[0], linear[1], angular[2]]),
        _ => out.extend(linear.into_iter().chain(angular)),
    }
}

/// `a × b`.
fn cross(g: &mut Graph, a: Vec3, b: Vec3) -> Vec3 {
    let mut term = |i: usize, j: usize| {
        let x = g.mul(a[i], b[j]);
        let y = g.mul(a[j], b[i]);
        g.sub(x, y)
    };
    [term(1, 2), term(2, 0), term(0, 1)]
}

fn add(g: &mut Graph, a: Vec3, b: Vec3) -> Vec3 {
    [0, 1, 2].map(|i| g.add(a[i], b[i]))
}

fn scale(g: &mut Graph, a: Vec3, s: ExprId) -> Vec3 {
    a.map(|x| g.mul(x, s))
}
