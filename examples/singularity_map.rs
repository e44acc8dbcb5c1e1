//! Singularity map of the general 3-RPR: `σ_min(B_p)` (Type II) and the
//! smallest leg-Jacobian `σ_min` (Type I) over an x-y grid of its workspace
//! at φ = 0.3, as SVG heat maps. Points the actuators (travel 0.4-3.6)
//! cannot reach are grey, so the workspace boundary shows.
//!
//! `cargo run --release --example singularity_map [output directory]`

#[path = "three_rpr/legs.rs"]
#[allow(dead_code)]
mod legs;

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

fn draw(path: &str, cells: &[Vec<Cell>]) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1200, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        &format!("3-RPR singularity map at φ = {PHI} (grey: out of the actuators' reach)"),
        ("sans-serif", 22),
    )?;
    let panels = root.split_evenly((1, 2));
    let (dx, dy) = ((X.1 - X.0) / N as f64, (Y.1 - Y.0) / N as f64);
    for (panel, (title, pick)) in panels.iter().zip([
        (
            "Type II: σ_min(B_p)",
            (|c: (f64, f64)| c.0) as fn((f64, f64)) -> f64,
        ),
        ("Type I: smallest leg σ_min", |c: (f64, f64)| c.1),
    ]) {
        let max = cells
            .iter()
            .flatten()
            .flatten()
            .map(|c| pick(*c))
            .fold(0.0, f64::max);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{title} (max {max:.2})"), ("sans-serif", 18))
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
        // The bases, and the pose the other examples work around.
        chart.draw_series(
            [(0.0, 0.0), (4.0, 0.0), (1.5, 3.0)].map(|p| TriangleMarker::new(p, 8, BLACK.filled())),
        )?;
        chart.draw_series([Circle::new((1.5, 1.2), 5, BLUE.filled())])?;
    }
    root.present()?;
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
