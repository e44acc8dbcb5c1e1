//! The forward block N1 across the cycles of a control loop, keeping what
//! one cycle leaves for the next.

use nalgebra::{RealField, SVector};

use super::forward_block::{ForwardBlock, JointState, check_state, operational};
use crate::error::{Input, KinematicsError, check_finite};
use crate::leg::select;
use crate::mechanism::Layout;
use crate::solve::{FkOptions, FkStatus, Newton};

/// N1 (eqs. 4-6), cycle after cycle: `(q_a, q̇_a, q̈_a) → (x, ẋ, ẍ)` with
/// `J_c` and `J̇_c`, each cycle warm-started from the last.
///
/// What [`forward_block_warm`](crate::Control::forward_block_warm) computes
/// (forward kinematics from the predictor `q_p + (∂q_p/∂q_a) Δq_a`, then
/// `J_c` and `J̇_c` from the closure and factorisation it ended on), with the
/// iteration's closure, factorisation and output kept in place from one
/// cycle to the next instead of zeroed and built each cycle (for a Stewart
/// platform they are 16 KB). The sines and cosines of the legs' angles are
/// kept too, and moved to each cycle's guess by angle addition, with a
/// fresh `sin_cos` of every angle each [`Tracker::FRESH_EVERY`] cycles and
/// after a failed one: the answer is `forward_block_warm`'s to rounding
/// (within `10⁻¹³` relative), and bit for bit on the fresh cycles. What
/// that saves per cycle is measured in `kinematics-runtime/benches`.
///
/// Keep one tracker per loop, in place. Nothing is allocated.
#[derive(Clone, Debug)]
pub struct Tracker<
    M,
    T,
    const K: usize,
    const NC: usize,
    const NA: usize,
    const NP: usize,
    const R: usize,
> where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    newton: Newton<M, T, K, NC, NA, NP, R>,
    block: ForwardBlock<T, M::Pose<T>, K, NC, NA, NP>,
    /// Cycles since the sines and cosines were last computed afresh.
    moved: u32,
}

impl<M, T, const K: usize, const NC: usize, const NA: usize, const NP: usize, const R: usize>
    Tracker<M, T, K, NC, NA, NP, R>
where
    M: Layout<K, NC, NA, NP, R>,
    T: RealField + Copy,
{
    /// At most this many cycles in a row move the joints' sines and cosines
    /// by angle addition before one computes them afresh: a unit or two in
    /// the last place per move, so at most a few `10⁻¹⁵` in between.
    pub const FRESH_EVERY: u32 = 32;

    /// Starts tracking with N1 at `state`, forward kinematics from the
    /// passive joints of `q_c_guess` (what
    /// [`forward_block`](crate::Control::forward_block) computes).
    pub fn new(
        state: &JointState<T, NA>,
        q_c_guess: &SVector<T, NC>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<Self, KinematicsError<T>> {
        check_state(state)?;
        check_finite(q_c_guess.as_slice(), Input::AllJoints)?;
        let mut newton = Newton::zeroed();
        let block =
            newton.forward_block(state, &select(q_c_guess, &M::PASSIVE), params, options)?;
        Ok(Tracker {
            newton,
            block,
            moved: 0,
        })
    }

    /// One control cycle: N1 at `state`, from the last cycle's answer.
    ///
    /// On an error the last answer stays (and [`block`](Tracker::block)
    /// returns it): the next cycle starts from it.
    pub fn step(
        &mut self,
        state: &JointState<T, NA>,
        params: &M::Params<T>,
        options: &FkOptions<T>,
    ) -> Result<&ForwardBlock<T, M::Pose<T>, K, NC, NA, NP>, KinematicsError<T>> {
        check_state(state)?;
        let q_p = M::predict_passive(
            &state.q,
            &self.block.fk.q_c,
            &self.block.differential.dqp_dqa,
        );
        check_finite(q_p.as_slice(), Input::PassiveJoints)?;
        let guess = M::compose_joints(&state.q, &q_p);
        let fresh = self.moved >= Self::FRESH_EVERY;
        let moved = if fresh { 0 } else { self.moved };
        // Until this cycle succeeds, the next starts afresh.
        self.moved = Self::FRESH_EVERY;
        if fresh {
            self.newton.start(guess, params);
        } else {
            self.newton.move_to(guess, params);
        }
        let mut fk = self.newton.run(params, options)?;
        let previous = &self.block.fk;
        let branch = previous.branch;
        if (!fk.status.closed() || fk.changed_mode_from(branch)) && previous.status.closed() {
            // A jump too far for Newton from the prediction, or one that
            // lands in another assembly mode: in steps from the last
            // answer (a Newton homotopy), and if that fails too, the
            // first answer again, its closure held for the differential.
            match self
                .newton
                .homotopy(previous.q_c, &state.q, params, options)?
            {
                Some(stepped) => fk = stepped,
                None => {
                    self.newton.start(guess, params);
                    fk = self.newton.run(params, options)?;
                }
            }
            if fk.changed_mode_from(branch) && fk.status == FkStatus::Converged {
                fk.status = FkStatus::AssemblyModeChanged;
            }
        }
        // A passive revolute joint on its turn nearest the last answer
        // (the closure held is periodic in it).
        M::unwind(&mut self.newton.q_c, &previous.q_c);
        fk.q_c = self.newton.q_c;
        let differential = self.newton.differential(state, params, options)?;
        // Field by field, not built and then moved in: the block is large.
        self.block.state = operational(
            fk.pose,
            &differential.jacobian,
            &differential.jacobian_dot,
            state,
        );
        self.block.fk = fk;
        self.block.differential = differential;
        self.moved = moved + 1;
        Ok(&self.block)
    }

    /// The last cycle's output.
    pub fn block(&self) -> &ForwardBlock<T, M::Pose<T>, K, NC, NA, NP> {
        &self.block
    }
}
