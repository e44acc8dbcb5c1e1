// The operational-space loop of the paper's Figure 2 at a fixed rate, on a
// kinematic plant: the actuators follow their velocity commands, within
// their travel limits. Shared by the `track` example and its test.

use kinematics::Control;
use kinematics::control::{ControlOptions, JointState, Reference};
use nalgebra::SVector;

/// One control cycle, as recorded.
#[derive(Clone, Debug)]
pub(crate) struct Sample {
    pub(crate) t: f64,
    /// The reference and achieved position in the plane of the plot.
    pub(crate) reference_xy: (f64, f64),
    pub(crate) achieved_xy: (f64, f64),
    /// `‖W (x_ref ⊖ x)‖` before the clamp.
    pub(crate) error: f64,
    /// Whether the clamp shortened the error.
    pub(crate) clamped: bool,
    /// Actuator positions.
    pub(crate) q_a: Vec<f64>,
    /// `σ_min(B_p)` (Type II margin) and the smallest leg `σ_min` (Type I).
    pub(crate) sigma_type_two: f64,
    pub(crate) sigma_type_one: f64,
    /// The damping `J*` used, and the smallest singular value of the
    /// weighted `J_c` it inverted.
    pub(crate) lambda: f64,
    pub(crate) sigma_jacobian: f64,
}

/// What the loop needs besides the mechanism (`NT` task rows, `NA`
/// actuators).
pub(crate) struct Loop<const NT: usize, const NA: usize> {
    /// Control period, seconds.
    pub(crate) dt: f64,
    /// Proportional gain on `Δq_a`, 1/s.
    pub(crate) gain: f64,
    /// Actuator travel.
    pub(crate) lower: SVector<f64, NA>,
    pub(crate) upper: SVector<f64, NA>,
    pub(crate) options: ControlOptions<f64, NT>,
}

/// Runs the loop for `steps` cycles from the joints `q_c` (closed at the
/// start of the reference). Stops early, returning what it has, if a step
/// fails (it reports why).
#[allow(clippy::too_many_arguments)]
pub(crate) fn run<
    M,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
    const NT: usize,
>(
    _mechanism: M,
    params: &M::Params<f64>,
    mut q_c: SVector<f64, NC>,
    setup: &Loop<NT, NA>,
    steps: usize,
    reference: impl Fn(f64) -> Reference<f64, M::Pose<f64>, NT>,
    xy: impl Fn(&M::Pose<f64>) -> (f64, f64),
) -> (Vec<Sample>, Option<String>)
where
    M: Control<K, NC, NA, NP, R, NT>,
{
    let mut samples = Vec::with_capacity(steps);
    let mut state = JointState {
        q: M::active(&q_c),
        q_dot: SVector::zeros(),
        q_ddot: SVector::zeros(),
    };
    // N1 by a tracker: each cycle warm-started from the last, its
    // workspace kept in place.
    let mut tracker = match M::tracker(&state, &q_c, params, &setup.options.fk) {
        Ok(tracker) => tracker,
        Err(e) => return (samples, Some(format!("t = 0: {e}"))),
    };
    for k in 0..steps {
        let t = k as f64 * setup.dt;
        let r = reference(t);
        let step = match tracker
            .step(&state, params, &setup.options.fk)
            .and_then(|forward| M::control_step_after(&r, forward, &setup.options))
        {
            Ok(step) => step,
            Err(e) => return (samples, Some(format!("t = {t:.3} s: {e}"))),
        };
        q_c = step.forward.fk.q_c;
        let margins = M::singularities(&q_c, params);
        samples.push(Sample {
            t,
            reference_xy: xy(&r.pose),
            achieved_xy: xy(&step.forward.state.pose),
            error: step.unclamped_norm,
            clamped: step.unclamped_norm >= setup.options.d_max,
            q_a: state.q.as_slice().to_vec(),
            sigma_type_two: margins.type_two.sigma_min,
            sigma_type_one: margins.type_one.conditioning.sigma_min,
            lambda: step.inverse.lambda,
            sigma_jacobian: step.inverse.sigma_min,
        });
        // Resolved-rate command with feedback: q̇ = q̇_a + Δq̇_a + K Δq_a,
        // integrated by the plant and held within the actuators' travel.
        let command = state.q_dot + step.correction.dq_dot + step.correction.dq * setup.gain;
        let next = (state.q + command * setup.dt)
            .sup(&setup.lower)
            .inf(&setup.upper);
        let q_dot = (next - state.q) / setup.dt;
        state = JointState {
            q: next,
            q_ddot: (q_dot - state.q_dot) / setup.dt,
            q_dot,
        };
    }
    (samples, None)
}
