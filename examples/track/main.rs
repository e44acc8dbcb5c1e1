//! The operational-space loop of the paper's Figure 2 tracking references
//! on the 3-RPR and the Stewart-Gough platform, with SVG plots.
//!
//! `cargo run --release --example track [output directory]` writes
//! `track_3rpr.svg`, `track_3rpr_out_of_reach.svg` and `track_stewart.svg`
//! (by default into `examples/pictures/`).

// The legs and mechanisms: `tests/fixtures/src/three_rpr.rs`, shared with the tests.
use fixtures::three_rpr as legs;
mod plot;
mod scenarios;
mod sim;
// The Stewart platform: `tests/fixtures/src/stewart.rs`, shared with the tests.
use fixtures::stewart;

#[cfg(test)]
mod tests;

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "examples/pictures".to_string());
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("cannot create {dir}: {e}");
        return;
    }
    for scenario in scenarios::all() {
        let (samples, stopped) = (scenario.run)();
        let worst = samples
            .iter()
            .skip(samples.len() / 4)
            .map(|s| s.error)
            .fold(0.0, f64::max);
        let last = samples.last().map_or(f64::NAN, |s| s.error);
        let clamped = samples.iter().filter(|s| s.clamped).count();
        println!(
            "{}: {} cycles, error after the first quarter ≤ {worst:.2e} (final {last:.2e}), clamp active in {clamped} cycles{}",
            scenario.name,
            samples.len(),
            stopped
                .map(|s| format!(", stopped: {s}"))
                .unwrap_or_default()
        );
        let path = format!("{dir}/{}.svg", scenario.file);
        match plot::write(&path, scenario.name, &samples, scenario.d_max) {
            Ok(()) => println!("  wrote {path}"),
            Err(e) => eprintln!("  could not write {path}: {e}"),
        }
    }
}
