// The report every mechanism example prints: IK for a target pose, FK back
// from a perturbed guess, J_c, J̇_c and the singularity margins.

use core::fmt::Debug;

use kinematics::DifferentialOptions;
use kinematics::{FkOptions, FkStatus, IkOptions, IkStatus, Kinematics};
use nalgebra::{SMatrix, SVector};

/// Prints the report of `M` (given as its value, so that its sizes are
/// inferred), or the reason it stops.
pub(crate) fn print_report<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
>(
    _mechanism: M,
    title: &str,
    target: &M::Pose<f64>,
    seed: &SVector<f64, NC>,
    params: &M::Params<f64>,
    q_a_dot: &SVector<f64, NA>,
) where
    M: Kinematics<K, NC, NA, NP, R>,
    M::Pose<f64>: Debug,
{
    println!(
        "{title}: {} legs, {NC} joints ({NA} active, {NP} passive), {K} task rows",
        M::N_LEGS
    );
    println!("  target pose: {target:?}");
    let ik = match M::inverse_kinematics(target, seed, params, &IkOptions::default()) {
        Ok(ik) if ik.status == IkStatus::Converged => ik,
        Ok(ik) => return println!("  IK: {:?} ({:?})", ik.status, ik.legs),
        Err(e) => return println!("  IK: {e}"),
    };
    println!(
        "  IK: converged in ≤ {} iterations per leg; q_a = {:.4?}",
        ik.legs.iterations,
        ik.q_a.as_slice()
    );
    let guess = M::passive(&ik.q_c) + SVector::<f64, NP>::repeat(0.02);
    let fk = match M::forward_kinematics(&ik.q_a, &guess, params, &FkOptions::default()) {
        Ok(fk) if fk.status == FkStatus::Converged => fk,
        Ok(fk) => return println!("  FK: {:?} after {} iterations", fk.status, fk.iterations),
        Err(e) => return println!("  FK: {e}"),
    };
    let back = M::pose_error(target, &fk.pose);
    println!(
        "  FK back from passive joints 0.02 off: {} iterations, residual {:.1e}, pose error {:.1e}",
        fk.iterations,
        fk.residual,
        back.amax()
    );
    let d = match M::differential(
        &fk.q_c,
        Some(q_a_dot),
        params,
        &DifferentialOptions::default(),
    ) {
        Ok(d) => d,
        Err(e) => return println!("  J_c: {e}"),
    };
    print_matrix("J_c", &d.jacobian);
    if M::TASK_SPACE {
        // Every actuator a function of the pose alone: forward kinematics
        // on the pose itself, from the target moved by 0.01 on each row.
        let guess = M::pose_moved(target, &SVector::<f64, K>::repeat(0.01));
        let options = FkOptions::default();
        match M::forward_kinematics_task_space(&ik.q_a, &guess, params, &options).and_then(|on| {
            let rates = M::task_space_differential(&on, None, &DifferentialOptions::default())?;
            Ok((on, rates.jacobian))
        }) {
            Ok((on, jacobian)) => println!(
                "  FK on the pose from 0.01 off: {:?} in {} iterations, pose error {:.1e}, J_c as above to {:.1e}",
                on.status,
                on.iterations,
                M::pose_error(target, &on.pose).amax(),
                (jacobian - d.jacobian).amax()
            ),
            Err(e) => println!("  FK on the pose: {e}"),
        }
    }
    print_matrix(
        &format!("J̇_c for q̇_a = {:.2?}", q_a_dot.as_slice()),
        &d.jacobian_dot,
    );
    let s = M::singularities(&fk.q_c, params);
    println!(
        "  Type II: σ_min(B_p) = {:.4}, cond = {:.1}; Type I: worst leg {} with σ_min = {:.4}, cond = {:.1}",
        s.type_two.sigma_min,
        s.type_two.condition_number(),
        s.type_one.leg,
        s.type_one.conditioning.sigma_min,
        s.type_one.conditioning.condition_number()
    );
}

fn print_matrix<const R: usize, const C: usize>(name: &str, m: &SMatrix<f64, R, C>) {
    println!("  {name} =");
    for r in 0..R {
        let row: Vec<String> = (0..C).map(|c| format!("{:9.4}", m[(r, c)])).collect();
        println!("    [{}]", row.join(" "));
    }
}
