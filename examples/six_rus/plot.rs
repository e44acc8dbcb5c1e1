// The picture of a 6-RUS run: the platform's height and roll, commanded and
// reached, and the six motor angles.

use plotters::prelude::*;

use super::run::{SECONDS, Sample};

/// Writes the SVG.
pub(crate) fn write(path: &str, samples: &[Sample]) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1200, 900)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "6-RUS driven from poses: inverse kinematics to the motors, forward kinematics back",
        ("sans-serif", 22),
    )?;
    let panels = root.split_evenly((3, 1));
    let series = |f: fn(&Sample) -> (f64, f64)| samples.iter().map(move |s| (s.t, f(s)));
    let range = |values: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        let pad = 0.05 * (hi - lo).max(1e-6);
        (lo - pad)..(hi + pad)
    };
    for (panel, caption, unit, pick) in [
        (
            &panels[0],
            "platform height z",
            "z [m]",
            (|s: &Sample| s.z) as fn(&Sample) -> (f64, f64),
        ),
        (
            &panels[1],
            "platform roll (rotation vector, x)",
            "roll [rad]",
            |s: &Sample| s.roll,
        ),
    ] {
        let y = range(&mut series(pick).flat_map(|(_, (a, b))| [a, b]));
        let mut chart = ChartBuilder::on(panel)
            .caption(caption, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..SECONDS, y)?;
        chart.configure_mesh().x_desc("t [s]").y_desc(unit).draw()?;
        chart
            .draw_series(LineSeries::new(
                series(pick).map(|(t, (r, _))| (t, r)),
                BLUE.stroke_width(4),
            ))?
            .label("reference")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(4)));
        chart
            .draw_series(LineSeries::new(
                series(pick).map(|(t, (_, f))| (t, f)),
                RED.stroke_width(1),
            ))?
            .label("forward kinematics of the motors")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.8))
            .draw()?;
    }
    let y = range(
        &mut samples
            .iter()
            .flat_map(|s| s.motors.iter().copied().collect::<Vec<_>>()),
    );
    let mut chart = ChartBuilder::on(&panels[2])
        .caption("motor (crank) angles", ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..SECONDS, y)?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc("angle [rad]")
        .draw()?;
    for m in 0..6 {
        let colour = Palette99::pick(m).to_rgba();
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.t, s.motors[m])),
                colour.stroke_width(2),
            ))?
            .label(format!("motor {}", m + 1))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    root.present()?;
    Ok(())
}
