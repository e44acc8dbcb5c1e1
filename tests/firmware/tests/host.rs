//! The firmware's results against the same library on the host: every
//! line the board printed (`FIRMWARE_OUTPUT`, the file `.ci/run` captures
//! from QEMU) equal, bit for bit, to the host's. Both run the same `f32`
//! code with libm's functions (no `std` in the library), and both FPUs
//! round each IEEE operation the same way, so nothing may differ. Without
//! the file, the host's results are checked on their own.

use firmware::Report;

/// The lines the board prints.
#[derive(Default)]
struct Lines {
    lines: Vec<String>,
    failures: Vec<String>,
    values: Vec<(String, Vec<f32>)>,
}

impl Report for Lines {
    fn values(&mut self, name: &str, values: &[f32]) {
        let bits: String = values
            .iter()
            .map(|v| format!(" {:08x}", v.to_bits()))
            .collect();
        self.lines.push(format!("{name}:{bits}"));
        self.values.push((name.to_string(), values.to_vec()));
    }

    fn failed(&mut self, name: &str) {
        let line = format!("{name}: failed");
        self.lines.push(line.clone());
        self.failures.push(line);
    }
}

fn host() -> Lines {
    let mut lines = Lines::default();
    firmware::run(&mut lines);
    lines
}

#[test]
fn the_host_runs_every_step_and_tracks_both_references() {
    let host = host();
    assert!(host.failures.is_empty(), "{:?}", host.failures);
    let cycles = firmware::CYCLES / 100;
    // Each mechanism: IK, FK (its pose off the target and its joints), J_c,
    // J̇_c, the margins,
    // the actuators every 100 cycles and the last error.
    let expected = |name: &str| {
        host.values
            .iter()
            .filter(|(n, _)| n.starts_with(name))
            .count()
    };
    assert_eq!(expected("3rpr"), 6 + cycles + 1);
    assert_eq!(expected("stewart"), 6 + cycles + 1);
    for (name, values) in &host.values {
        assert!(values.iter().all(|v| v.is_finite()), "{name}: {values:?}");
        // The loop keeps up with the reference: the last pose error is
        // under the clamp's bound.
        if name.ends_with("last error") {
            assert!(values[0] < 0.02, "{name}: {values:?}");
        }
    }
}

#[test]
fn the_board_prints_what_the_host_computes() {
    let Ok(path) = std::env::var("FIRMWARE_OUTPUT") else {
        eprintln!("FIRMWARE_OUTPUT not set: no board output to compare (`.ci/run` sets it)");
        return;
    };
    let board = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    // (The measured regions' names and stack depths are the board's own,
    // and the measurement plugin's counts, where it ran, are QEMU's.)
    let measured = ["region: ", "stack: ", "regions: "];
    let board: Vec<&str> = board
        .lines()
        .map(str::trim_end)
        .filter(|l| !l.is_empty() && !measured.iter().any(|m| l.starts_with(m)))
        .collect();
    let host = host();
    for (i, line) in host.lines.iter().enumerate() {
        let on_board = board.get(i).copied().unwrap_or("(nothing)");
        assert_eq!(on_board, line, "line {} differs", i + 1);
    }
    assert_eq!(
        board.len(),
        host.lines.len(),
        "the board printed more: {:?}",
        &board[host.lines.len().min(board.len())..]
    );
}

#[test]
fn single_precision_kinematics_follows_double_over_the_loop() {
    // The target: within 1e-5 (measured: 3.2e-6 for the 3-RPR,
    // 5.4e-6 for the Stewart platform).
    for mechanism in [firmware::Mechanism::ThreeRpr, firmware::Mechanism::Stewart] {
        let gap = firmware::jacobian_gap(mechanism).expect("every solve succeeds");
        eprintln!(
            "{mechanism:?}: f32 J_c within {gap:e} of f64's, relative, over {} cycles",
            firmware::CYCLES
        );
        assert!(gap <= 1e-5, "{mechanism:?}: {gap:e}");
    }
}
