//! Task redundancy: the 3-RPR commanded on its position `(x, y)` only, its
//! orientation `φ` left free. The free degree of freedom carries a
//! secondary objective in the null space of the task: here the platform
//! turns so as to keep away from Type II singularities (up the gradient of
//! `σ_min(B_p)`) while it follows a circle. Two runs, without and with the
//! objective, drawn side by side.
//!
//! `cargo run --release --example task_redundant [output directory]`
//! draws them; `cargo run --release --example task_redundant -- --json`
//! prints the runs' numbers as JSON instead.

// The legs and mechanisms: `tests/fixtures/src/three_rpr.rs`, shared with the tests.
pub(crate) use fixtures::three_rpr as legs;

use core::f64::consts::PI;

use kinematics::control::{ControlOptions, Damping, JointState, Reference, SecondaryMotion};
use kinematics::{Control, FkOptions, IkOptions, Kinematics, PlanarPose};
use nalgebra::{Vector2, Vector3};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

kinematics::mechanism! {
    /// The well-conditioned 3-RPR, its controller commanding the position only.
    pub planar mechanism ThreeRprXy {
        legs: legs::Rpr, legs::Rpr, legs::Rpr;
        closure: x, y, phi;
        task: x, y;
    }
}

const DT: f64 = 0.002;
const SECONDS: f64 = 8.0;
const GAIN: f64 = 20.0;
/// The actuators' travel, m; its middle is 2.0.
const TRAVEL: (f64, f64) = (0.5, 3.5);
/// `k` of `q̇_0 = k ∇σ_min(B_p)`.
const GRADIENT_GAIN: f64 = 0.5;
/// The step of the gradient's central differences, m.
const GRADIENT_STEP: f64 = 1e-5;

/// The reference: a circle of radius 0.2 m about (1.5, 1.2), once in 4 s.
fn reference(t: f64) -> ThreeRprXyReference<f64> {
    let w = 2.0 * PI / 4.0;
    let (s, c) = (w * t).sin_cos();
    Reference {
        pose: PlanarPose::new(1.5 + 0.2 * c, 1.2 + 0.2 * s, 0.0),
        velocity: Vector2::new(-0.2 * w * s, 0.2 * w * c),
        acceleration: Vector2::new(-0.2 * w * w * c, -0.2 * w * w * s),
    }
}

/// One cycle, as recorded.
pub(crate) struct Sample {
    t: f64,
    xy: (f64, f64),
    phi: f64,
    error: f64,
    sigma_min: f64,
}

/// `σ_min(B_p)` with the actuators at `q_a`, the loop closed from the
/// passive joints of `q_c`.
fn margin(
    q_a: &Vector3<f64>,
    q_c: &ThreeRprXyJoints<f64>,
    params: &ThreeRprXyParams<f64>,
) -> Option<f64> {
    let fk = ThreeRprXy::forward_kinematics(
        q_a,
        &ThreeRprXy::passive(q_c),
        params,
        &FkOptions::default(),
    )
    .ok()?;
    Some(
        ThreeRprXy::singularities(&fk.q_c, params)
            .type_two
            .sigma_min,
    )
}

/// `k ∇σ_min(B_p)` over the actuators, by central differences.
fn away_from_singularity(
    q_a: &Vector3<f64>,
    q_c: &ThreeRprXyJoints<f64>,
    params: &ThreeRprXyParams<f64>,
) -> SecondaryMotion<f64, 3> {
    let gradient = Vector3::from_fn(|i, _| {
        let e = Vector3::ith(i, GRADIENT_STEP);
        match (
            margin(&(q_a + e), q_c, params),
            margin(&(q_a - e), q_c, params),
        ) {
            (Some(up), Some(down)) => (up - down) / (2.0 * GRADIENT_STEP),
            _ => 0.0,
        }
    });
    SecondaryMotion {
        q_dot: gradient * GRADIENT_GAIN,
        q_ddot: Vector3::zeros(),
    }
}

/// The loop at 500 Hz for 8 s, with the objective or without.
pub(crate) fn run(objective: bool) -> Result<Vec<Sample>, String> {
    let p = legs::general_params();
    let params = ThreeRprXyParams(p.0, p.1, p.2);
    let start = reference(0.0).pose;
    let mut q_c = ThreeRprXy::inverse_kinematics(
        &PlanarPose::new(start.x, start.y, 0.3),
        &legs::general_seed(),
        &params,
        &IkOptions::default(),
    )
    .map_err(|e| e.to_string())?
    .q_c;
    let options = ControlOptions {
        d_max: 0.05,
        damping: Damping::Adaptive {
            lambda_max: 0.05,
            epsilon: 0.05,
        },
        weights: ThreeRprXy::task_weights(0.5),
        fk: FkOptions::default(),
    };
    let (lower, upper) = (Vector3::repeat(TRAVEL.0), Vector3::repeat(TRAVEL.1));
    let mut state = JointState {
        q: ThreeRprXy::active(&q_c),
        q_dot: Vector3::zeros(),
        q_ddot: Vector3::zeros(),
    };
    let mut tracker =
        ThreeRprXy::tracker(&state, &q_c, &params, &options.fk).map_err(|e| e.to_string())?;
    let steps = (SECONDS / DT).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * DT;
        let r = reference(t);
        let step = tracker
            .step(&state, &params, &options.fk)
            .and_then(|forward| {
                if objective {
                    let secondary = away_from_singularity(&state.q, &q_c, &params);
                    ThreeRprXy::control_step_after_with(&r, forward, &state, &options, &secondary)
                } else {
                    // The pseudo-inverse's least-norm motion, φ left to drift.
                    ThreeRprXy::control_step_after(&r, forward, &options)
                }
            })
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        q_c = step.forward.fk.q_c;
        let pose = step.forward.state.pose;
        samples.push(Sample {
            t,
            xy: (pose.x, pose.y),
            phi: pose.phi,
            error: step.unclamped_norm,
            sigma_min: ThreeRprXy::singularities(&q_c, &params).type_two.sigma_min,
        });
        // Resolved-rate command with feedback, as in the `track` example.
        let command = state.q_dot + step.correction.dq_dot + step.correction.dq * GAIN;
        let next = (state.q + command * DT).sup(&lower).inf(&upper);
        let q_dot = (next - state.q) / DT;
        state = JointState {
            q: next,
            q_ddot: (q_dot - state.q_dot) / DT,
            q_dot,
        };
    }
    Ok(samples)
}

/// The smallest `σ_min(B_p)` of a run, and its largest task error after
/// the first 0.1 s.
pub(crate) fn summary(samples: &[Sample]) -> (f64, f64) {
    samples
        .iter()
        .filter(|s| s.t >= 0.1)
        .fold((f64::INFINITY, 0.0f64), |(m, e), s| {
            (m.min(s.sigma_min), e.max(s.error))
        })
}

type Panel<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn draw(path: &str, plain: &[Sample], guided: &[Sample]) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1200, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "3-RPR commanded on (x, y): the free φ turned away from Type II singularities",
        ("sans-serif", 22),
    )?;
    let panels = root.split_evenly((2, 2));
    let runs = [
        ("φ free, no objective", plain, RED),
        ("φ up the gradient of σ_min(B_p)", guided, BLUE),
    ];

    // The path: both runs on the reference circle.
    let mut chart = new_chart(
        &panels[0],
        "path of the platform centre",
        1.2..1.8,
        0.9..1.6,
    )?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()?;
    for (label, samples, colour) in runs {
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| s.xy),
                colour.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    legend(&mut chart)?;

    // The orientation the task leaves free.
    let (p0, p1) = range(runs.iter().flat_map(|(_, s, _)| s.iter().map(|s| s.phi)));
    let mut chart = new_chart(
        &panels[1],
        "orientation φ (not commanded)",
        0.0..SECONDS,
        p0..p1,
    )?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("φ [rad]")
        .draw()?;
    for (label, samples, colour) in runs {
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.t, s.phi)),
                colour.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    legend(&mut chart)?;

    // The Type II margin the objective climbs.
    let (_, s1) = range(
        runs.iter()
            .flat_map(|(_, s, _)| s.iter().map(|s| s.sigma_min)),
    );
    let mut chart = new_chart(
        &panels[2],
        "Type II margin σ_min(B_p)",
        0.0..SECONDS,
        0.0..s1,
    )?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("σ_min(B_p) (lengths in m, angles in rad)")
        .draw()?;
    for (label, samples, colour) in runs {
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.t, s.sigma_min)),
                colour.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    legend(&mut chart)?;

    // The task error: the secondary motion does not disturb it.
    let mut chart = ChartBuilder::on(&panels[3])
        .caption("task error ‖x_ref ⊖ x‖ on x, y", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..SECONDS, (1e-9..1e-1).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("error [m]")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()?;
    for (label, samples, colour) in runs {
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.t, s.error.max(1e-9))),
                colour.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    legend(&mut chart)?;
    root.present()?;
    Ok(())
}

/// The range of `values`, widened by 5 % each way.
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    let pad = 0.05 * (hi - lo).max(1e-6);
    (lo - pad, hi + pad)
}

/// A chart of linear axes.
type Linear<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn new_chart<'a, 'b: 'a>(
    area: &'a Panel<'b>,
    caption: &str,
    x: core::ops::Range<f64>,
    y: core::ops::Range<f64>,
) -> Result<Linear<'a, 'b>, Box<dyn std::error::Error>> {
    Ok(ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(x, y)?)
}

fn legend<'a, 'b: 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
) -> Result<(), Box<dyn std::error::Error>> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    Ok(())
}

/// Each run's numbers: the smallest `σ_min(B_p)` and the largest task
/// error after the first 0.1 s, and the range `φ` swept.
pub(crate) fn json(plain: &[Sample], guided: &[Sample]) -> serde_json::Value {
    let runs: Vec<serde_json::Value> = [
        ("none", plain),
        ("up the gradient of sigma_min(B_p)", guided),
    ]
    .iter()
    .map(|(objective, samples)| {
        let (margin, error) = summary(samples);
        let (lo, hi) = samples
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.phi), hi.max(s.phi))
            });
        serde_json::json!({
            "objective": objective,
            "cycles": samples.len(),
            "min_sigma_min_b_p": margin,
            "max_task_error_m": error,
            "phi_range_rad": [lo, hi],
        })
    })
    .collect();
    serde_json::json!({
        "mechanism": "3-RPR",
        "closure_rows": ["x", "y", "phi"],
        "task_rows": ["x", "y"],
        "cycle_s": DT,
        "seconds": SECONDS,
        "reference": "circle of radius 0.2 m about (1.5, 1.2) m, once in 4 s",
        "runs": runs,
    })
}

#[cfg(test)]
mod tests;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let json_out = args.iter().any(|a| a == "--json");
    let dir = args
        .iter()
        .find(|a| !a.starts_with("--"))
        .cloned()
        .unwrap_or_else(|| "examples/pictures".to_string());
    let (plain, guided) = match (run(false), run(true)) {
        (Ok(p), Ok(g)) => (p, g),
        (Err(e), _) | (_, Err(e)) => return eprintln!("the loop stopped: {e}"),
    };
    if json_out {
        match serde_json::to_string_pretty(&json(&plain, &guided)) {
            Ok(s) => println!("{s}"),
            Err(e) => eprintln!("could not format the report: {e}"),
        }
        return;
    }
    for (name, samples) in [
        ("φ free, no objective", &plain),
        ("φ up the gradient of σ_min(B_p)", &guided),
    ] {
        let (margin, error) = summary(samples);
        println!("{name}: σ_min(B_p) at least {margin:.3}, task error at most {error:.1e} m");
    }
    if let Err(e) = std::fs::create_dir_all(&dir) {
        return eprintln!("cannot create {dir}: {e}");
    }
    let path = format!("{dir}/task_redundant_3rpr.svg");
    match draw(&path, &plain, &guided) {
        Ok(()) => println!("wrote {path}"),
        Err(e) => eprintln!("could not write {path}: {e}"),
    }
}
