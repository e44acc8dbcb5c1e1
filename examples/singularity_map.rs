//! Singularity map of the general 3-RPR: `σ_min(B_p)` (Type II) and the
//! smallest leg-Jacobian `σ_min` (Type I) over an x-y grid of its workspace
//! at φ = 0.3, as SVG heat maps with their colour scales. Points the
//! actuators (travel 0.4-3.6 m) cannot reach are grey, so the workspace
//! boundary shows; the grey holes inside it are where one leg would be
//! shorter than its 0.4 m.
//!
//! `cargo run --release --example singularity_map [output directory]`

// The legs and mechanisms: `tests/fixtures/src/three_rpr.rs`, shared with the tests.
use fixtures::three_rpr as legs;

use kinematics::{IkOptions, IkStatus, Kinematics, PlanarPose};
use legs::ThreeRpr;
use plotters::prelude::*;

const N: usize = 50;
const X: (f64, f64) = (0.0, 4.0);
const Y: (f64, f64) = (-0.5, 3.5);
const PHI: f64 = 0.3;
const TRAVEL: (f64, f64) = (0.4, 3.6);

/// `(σ_min(B_p), min leg σ_min)` at a grid point, or `None` out of reach.
type Cell = Option<(f64, f64)>;

fn map() -> Vec<Vec<Cell>> {
    let params = legs::general_params();
    let mut seed = legs::general_seed();
    let mut rows = Vec::with_capacity(N);
    for j in 0..N {
        let y = Y.0 + (Y.1 - Y.0) * (j as f64 + 0.5) / N as f64;
        let mut row = vec![None; N];
        // Serpentine scan: each point seeded from its neighbour.
        let order: Vec<usize> = if j % 2 == 0 {
            (0..N).collect()
        } else {
            (0..N).rev().collect()
        };
        for i in order {
            let x = X.0 + (X.1 - X.0) * (i as f64 + 0.5) / N as f64;
            let Ok(ik) = ThreeRpr::inverse_kinematics(
                &PlanarPose::new(x, y, PHI),
                &seed,
                &params,
                &IkOptions::default(),
            ) else {
                continue;
            };
            if matches!(ik.status, IkStatus::DidNotConverge { .. }) {
                continue;
            }
            seed = ik.q_c;
            if ik
                .q_a
                .iter()
                .all(|rho| (TRAVEL.0..=TRAVEL.1).contains(&rho.abs()))
            {
                let s = ThreeRpr::singularities(&ik.q_c, &params);
                row[i] = Some((s.type_two.sigma_min, s.type_one.conditioning.sigma_min));
            }
        }
        rows.push(row);
    }
    rows
}

fn colour(v: f64, max: f64) -> RGBColor {
    // Dark red at a singularity through yellow to pale green far from it.
    let t = (v / max).clamp(0.0, 1.0).sqrt();
    let hsl = HSLColor(0.33 * t, 0.85, 0.3 + 0.4 * t);
    let (r, g, b) = hsl.rgb();
    RGBColor(r, g, b)
}

/// One panel's value at a cell.
type Pick = fn((f64, f64)) -> f64;

fn draw(path: &str, cells: &[Vec<Cell>]) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1300, 720)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        &format!("General 3-RPR: distance to singularity over x, y at φ = {PHI} rad"),
        ("sans-serif", 22),
    )?;
    let (maps, notes) = root.split_vertically(600);
    let panels: [(&str, Pick); 2] = [
        ("Type II (parallel): σ_min(B_p)", |c| c.0),
        ("Type I (serial): smallest leg-Jacobian σ_min", |c| c.1),
    ];
    for (area, (title, pick)) in maps.split_evenly((1, 2)).iter().zip(panels) {
        let max = cells
            .iter()
            .flatten()
            .flatten()
            .map(|c| pick(*c))
            .fold(0.0, f64::max);
        let (map_area, bar_area) = area.split_horizontally(area.dim_in_pixel().0 - 95);
        draw_map(&map_area, title, cells, pick, max)?;
        draw_colour_bar(&bar_area, max)?;
    }
    // The key: what the markers, the grey and the scale mean.
    let font = ("sans-serif", 15).into_font();
    notes.draw(&TriangleMarker::new((30, 14), 7, BLACK.filled()))?;
    notes.draw(&Text::new("base joints", (42, 6), font.clone()))?;
    notes.draw(&Circle::new((160, 14), 5, BLUE.filled()))?;
    notes.draw(&Text::new(
        "the pose the other examples work around",
        (172, 6),
        font.clone(),
    ))?;
    notes.draw(&Rectangle::new(
        [(490, 6), (506, 22)],
        RGBColor(200, 200, 200).filled(),
    ))?;
    notes.draw(&Text::new(
        "out of the actuators' reach: a leg would be shorter than 0.4 m or longer than 3.6 m",
        (514, 6),
        font.clone(),
    ))?;
    for (k, line) in [
        "The grey holes inside the workspace are where one leg's platform point comes within 0.4 m of its base.",
        "σ_min: the smallest singular value of B_p (Type II) or of the worst leg's Jacobian on x, y, φ (Type I), unweighted",
        "(lengths in m, angles in rad); it is 0 at a singularity: the dark red bands, where J_c (Type II) or an actuator's effect (Type I) is lost.",
    ]
    .into_iter()
    .enumerate()
    {
        notes.draw(&Text::new(line, (22, 34 + 22 * k as i32), font.clone()))?;
    }
    root.present()?;
    Ok(())
}

/// One heat map: the grid coloured by `pick`, the bases and the reference pose.
fn draw_map(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    title: &str,
    cells: &[Vec<Cell>],
    pick: Pick,
    max: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let (dx, dy) = ((X.1 - X.0) / N as f64, (Y.1 - Y.0) / N as f64);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(X.0..X.1, Y.0..Y.1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()?;
    chart.draw_series(cells.iter().enumerate().flat_map(|(j, row)| {
        row.iter().enumerate().map(move |(i, cell)| {
            let (x, y) = (X.0 + i as f64 * dx, Y.0 + j as f64 * dy);
            let fill = match cell {
                Some(c) => colour(pick(*c), max).filled(),
                None => RGBColor(200, 200, 200).filled(),
            };
            Rectangle::new([(x, y), (x + dx, y + dy)], fill)
        })
    }))?;
    chart.draw_series(
        [(0.0, 0.0), (4.0, 0.0), (1.5, 3.0)].map(|p| TriangleMarker::new(p, 8, BLACK.filled())),
    )?;
    chart.draw_series([Circle::new((1.5, 1.2), 5, BLUE.filled())])?;
    Ok(())
}

/// The colour scale of a map, from 0 to `max`.
fn draw_colour_bar(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    max: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut bar = ChartBuilder::on(area)
        .margin_top(48)
        .margin_bottom(50)
        .margin_right(10)
        .y_label_area_size(45)
        .build_cartesian_2d(0.0..1.0, 0.0..max)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc("σ_min")
        .y_labels(6)
        .y_label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .draw()?;
    const STEPS: usize = 100;
    bar.draw_series((0..STEPS).map(|k| {
        let (v0, v1) = (
            max * k as f64 / STEPS as f64,
            max * (k + 1) as f64 / STEPS as f64,
        );
        Rectangle::new(
            [(0.0, v0), (1.0, v1)],
            colour(0.5 * (v0 + v1), max).filled(),
        )
    }))?;
    Ok(())
}

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "examples/pictures".to_string());
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("cannot create {dir}: {e}");
        return;
    }
    let cells = map();
    let reachable = cells.iter().flatten().filter(|c| c.is_some()).count();
    let near = cells
        .iter()
        .flatten()
        .flatten()
        .filter(|c| c.0 < 0.02)
        .count();
    println!(
        "{reachable} of {} grid points in reach; {near} within σ_min(B_p) < 0.02 of a Type II singularity",
        N * N
    );
    let path = format!("{dir}/singularity_map_3rpr.svg");
    match draw(&path, &cells) {
        Ok(()) => println!("wrote {path}"),
        Err(e) => eprintln!("could not write {path}: {e}"),
    }
}
