// SVG plots of a tracking run: the path, the error, the actuators and the
// singularity margins, one panel each.

use plotters::prelude::*;

use super::sim::Sample;

type Result<T> = core::result::Result<T, Box<dyn std::error::Error>>;

fn range(values: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let lo = values.clone().fold(f64::INFINITY, f64::min);
    let hi = values.fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

/// Writes a 2 × 2 panel SVG of `samples` to `path`.
pub(crate) fn write(path: &str, title: &str, all: &[Sample], d_max: f64) -> Result<()> {
    // About a thousand points a curve: the SVG stays small, the curves smooth.
    let samples: Vec<Sample> = all
        .iter()
        .step_by((all.len() / 1000).max(1))
        .cloned()
        .collect();
    let samples = samples.as_slice();
    let root = SVGBackend::new(path, (1200, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 24))?;
    let panels = root.split_evenly((2, 2));
    let t_end = samples.last().map_or(1.0, |s| s.t);

    // Path: reference against achieved.
    let xs = samples
        .iter()
        .flat_map(|s| [s.reference_xy.0, s.achieved_xy.0]);
    let ys = samples
        .iter()
        .flat_map(|s| [s.reference_xy.1, s.achieved_xy.1]);
    let (x0, x1) = range(xs);
    let (y0, y1) = range(ys);
    let mut chart = ChartBuilder::on(&panels[0])
        .caption("path: reference and achieved", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| s.reference_xy),
            &BLUE,
        ))?
        .label("reference")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| s.achieved_xy),
            RED.stroke_width(2),
        ))?
        .label("achieved")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;

    // Tracking error on a log scale, with D_max marked.
    let floor = 1e-9;
    let e_hi = samples.iter().map(|s| s.error).fold(d_max, f64::max) * 2.0;
    let e_lo = samples
        .iter()
        .map(|s| s.error.max(floor))
        .fold(d_max, f64::min)
        / 2.0;
    let mut chart = ChartBuilder::on(&panels[1])
        .caption(
            "tracking error ‖W (x_ref ⊖ x)‖ (before the clamp)",
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, (e_lo..e_hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("error [m]")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()?;
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.t, s.error.max(floor))),
            RED.stroke_width(2),
        ))?
        .label("error")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart
        .draw_series(LineSeries::new(
            [(0.0, d_max), (t_end, d_max)],
            BLACK.mix(0.5),
        ))?
        .label("D_max (clamp)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.5)));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;

    // Actuator positions.
    let (q0, q1) = range(samples.iter().flat_map(|s| s.q_a.iter().copied()));
    let mut chart = ChartBuilder::on(&panels[2])
        .caption("actuator positions q_a", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, q0..q1)?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("leg length q_a [m]")
        .draw()?;
    let n_actuators = samples.first().map_or(0, |s| s.q_a.len());
    for i in 0..n_actuators {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.t, s.q_a[i])),
                color.stroke_width(2),
            ))?
            .label(format!("q_a{}", i + 1))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;

    // Singularity margins and the damping.
    let (_, s1) = range(samples.iter().flat_map(|s| {
        [
            s.sigma_type_two,
            s.sigma_type_one,
            s.sigma_jacobian,
            s.lambda,
        ]
    }));
    let mut chart = ChartBuilder::on(&panels[3])
        .caption(
            "singularity margins σ_min and damping λ",
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, 0.0..s1)?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("σ_min, λ (lengths in m, angles in rad)")
        .draw()?;
    for (label, color, get) in [
        (
            "Type II: σ_min(B_p)",
            BLUE,
            (|s: &Sample| s.sigma_type_two) as fn(&Sample) -> f64,
        ),
        ("Type I: min leg σ_min", GREEN, |s: &Sample| {
            s.sigma_type_one
        }),
        ("σ_min(W J_c)", BLACK, |s: &Sample| s.sigma_jacobian),
        ("λ of J*", MAGENTA, |s: &Sample| s.lambda),
    ] {
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.t, get(s))),
                color.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    root.present()?;
    Ok(())
}
