//! The first-order kinematics of the closed loop: `∂q_p/∂q_a`, `J_c` and
//! `J̇_c` (docs/math.md, "`J_c`" and "`J̇_c`"), which
//! [`Layout::differential_from`](super::Layout::differential_from) computes
//! from the closure and one factorisation of `B_p`; with redundant
//! actuation, the actuator motions that keep the loop closed
//! (docs/math.md, "Redundant actuation"); and the inverse Jacobian and
//! statics built on them.

use nalgebra::{RealField, SMatrix, SVector};

use crate::error::{Input, KinematicsError, check_finite};
use crate::linalg::Svd;

/// Where the first-order kinematics stop: the singular-value threshold
/// under which `B_p` ([`differential`](crate::Kinematics::differential), a
/// Type II singularity) or `J_c N`
/// ([`inverse_jacobian`](Differential::inverse_jacobian), a Type I one)
/// counts as singular.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct DifferentialOptions<T> {
    /// Singular when the smallest singular value is under this.
    pub singular_threshold: T,
}

impl<T: RealField + Copy> Default for DifferentialOptions<T> {
    /// `√ε` of the scalar type: 1.5e-8 in `f64`, 3.5e-4 in `f32`.
    fn default() -> Self {
        DifferentialOptions {
            singular_threshold: crate::scalar::sqrt(T::default_epsilon()),
        }
    }
}

/// The first-order kinematics of the closed loop at one configuration (what
/// each matrix is a derivative of:
/// [conventions](crate::conventions#jacobians-and-their-derivatives)).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct Differential<T, const K: usize, const NA: usize, const NP: usize> {
    /// `∂q_p/∂q_a = −B_p⁺ B_a` (`−B_p⁻¹ B_a` unless the actuators are
    /// redundant).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub dqp_dqa: SMatrix<T, NP, NA>,
    /// `J_c`: `ẋ = J_c q̇_a` on the closure rows, for every `q̇_a` that
    /// keeps the loop closed.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub jacobian: SMatrix<T, K, NA>,
    /// `J̇_c(q, q̇_a)` (zero when no `q̇_a` was given): `ẍ = J_c q̈_a + J̇_c q̇_a`
    /// along every motion that keeps the loop closed.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub jacobian_dot: SMatrix<T, K, NA>,
    /// `q̇_p = ∂q_p/∂q_a q̇_a` (zero when no `q̇_a` was given).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub q_p_dot: SVector<T, NP>,
    /// Which actuator motions keep the loop closed, when the actuators are
    /// redundant (more of them than degrees of freedom); `None` when every
    /// actuator motion does.
    pub actuation: Option<Actuation<T, NA>>,
}

/// The actuator motions that keep the loop closed when the actuators are
/// redundant (docs/math.md, "Redundant actuation"): only those in a
/// subspace do, and the actuator values themselves must agree.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct Actuation<T, const NA: usize> {
    /// `P`: the orthogonal projector onto the actuator rates that would
    /// open the loop; `q̇_a` keeps it closed exactly when `P q̇_a = 0`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub forbidden: SMatrix<T, NA, NA>,
    /// `−C⁺ r`: the actuator change, in the forbidden directions, that
    /// closes the loop to first order from the least-squares closure `r`
    /// of inconsistent actuator values (zero when they agree).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub position_correction: SVector<T, NA>,
    /// `q̈_c − P q̈_a`: what the actuator accelerations lack to keep the
    /// loop closed to second order along `q̇_a`, where `q̈_a` is the
    /// acceleration the differential was taken with (N1's; zero from
    /// [`differential`](crate::Kinematics::differential)). An acceleration
    /// keeps the loop closed exactly when `P q̈_a = q̈_c`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub acceleration_correction: SVector<T, NA>,
    /// The mechanism's degrees of freedom here: `NA` less the rank of the
    /// actuators' closure constraint `C` (`NA − (R − NP)` in general).
    pub degrees_of_freedom: usize,
}

/// The admissible actuator motions of a redundantly actuated closure
/// (docs/math.md, "Redundant actuation"), from `B_a`, `B_p`,
/// `M = B_p⁺ B_a`, the residual `r` and the drift `d`: the constraint
/// `C = B_a − B_p M` (`C q̇_a = 0` on the rates that keep the loop closed),
/// its row-space projector `P`, the corrections `−C⁺ r` and
/// `C⁺ d − P q̈_a`, and the degrees of freedom `NA − rank C`. Singular
/// values of `C` under `√ε` of its largest count as zero, and at most
/// `R − NP` count.
pub(crate) fn admissible<T, const R: usize, const NA: usize, const NP: usize>(
    b_a: &SMatrix<T, R, NA>,
    b_p: &SMatrix<T, R, NP>,
    m: &SMatrix<T, NP, NA>,
    residual: &SVector<T, R>,
    drift: &SVector<T, R>,
    q_a_ddot: Option<&SVector<T, NA>>,
) -> Actuation<T, NA>
where
    T: RealField + Copy,
{
    let svd = Svd::new(b_a - b_p * m);
    let rank = svd.rank(
        R.saturating_sub(NP),
        crate::scalar::sqrt(T::default_epsilon()),
    );
    let forbidden = svd.row_space(rank);
    let c_inverse = svd.pseudo_inverse(rank);
    let mut acceleration_correction = c_inverse * drift;
    if let Some(q_a_ddot) = q_a_ddot {
        acceleration_correction -= forbidden * q_a_ddot;
    }
    Actuation {
        forbidden,
        position_correction: -(c_inverse * residual),
        acceleration_correction,
        degrees_of_freedom: NA - rank,
    }
}

/// The inverse Jacobian of a closed loop, `q̇_a = J_inv ẋ`, and the statics
/// it gives (docs/math.md, "Redundant actuation").
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "T: crate::SerdeScalar"))]
pub struct InverseJacobian<T, const K: usize, const NA: usize> {
    /// `J_inv = (J_c N)⁺`, `N = I − P`: the actuator rates that keep the
    /// loop closed and move the platform at `ẋ`. `J_c⁻¹` for a mechanism
    /// actuated on all its degrees of freedom and no more; exact for
    /// every `ẋ` the mechanism can make.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub matrix: SMatrix<T, NA, K>,
    /// `A = J_c N`: `J_c` on the admissible actuator rates (`J_c` unless
    /// the actuators are redundant).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub admissible_jacobian: SMatrix<T, K, NA>,
    /// `I − A⁺A`: the projector onto the actuator torques that do no work
    /// on any admissible motion (internal forces, the antagonistic preload
    /// of redundant actuators). Zero unless the actuators are redundant.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_rows"))]
    pub internal: SMatrix<T, NA, NA>,
    /// The smallest of `A`'s singular values that must not vanish.
    pub sigma_min: T,
}

impl<T: RealField + Copy, const K: usize, const NA: usize, const NP: usize>
    Differential<T, K, NA, NP>
{
    /// The mechanism's degrees of freedom at this configuration: `NA`
    /// unless the actuators are redundant.
    pub fn degrees_of_freedom(&self) -> usize {
        self.actuation.map_or(NA, |a| a.degrees_of_freedom)
    }

    /// The inverse Jacobian, or `ActuationSingular` when `A = J_c N` has a
    /// singular value, of the `min(K, degrees of freedom)` that must not
    /// vanish, under the options' threshold (a Type I singularity).
    pub fn inverse_jacobian(
        &self,
        options: &DifferentialOptions<T>,
    ) -> Result<InverseJacobian<T, K, NA>, KinematicsError<T>> {
        let singular_threshold = options.singular_threshold;
        check_finite(self.jacobian.as_slice(), Input::Kinematics)?;
        let a = match &self.actuation {
            Some(actuation) => {
                self.jacobian * (SMatrix::<T, NA, NA>::identity() - actuation.forbidden)
            }
            None => self.jacobian,
        };
        let svd = Svd::new(a);
        let rank = K.min(self.degrees_of_freedom());
        let sigma_min = match rank {
            0 => T::zero(),
            r => svd.singular_values[r - 1],
        };
        if sigma_min < singular_threshold {
            return Err(KinematicsError::ActuationSingular {
                sigma_min,
                threshold: singular_threshold,
            });
        }
        let internal = if rank < NA {
            SMatrix::<T, NA, NA>::identity() - svd.row_space(rank)
        } else {
            SMatrix::zeros()
        };
        Ok(InverseJacobian {
            matrix: svd.pseudo_inverse(rank),
            admissible_jacobian: a,
            internal,
            sigma_min,
        })
    }
}

impl<T: RealField + Copy, const K: usize, const NA: usize> InverseJacobian<T, K, NA> {
    /// The actuator torques (forces, for prismatic actuators) that hold the
    /// task wrench `wrench` (the platform's generalised force on the
    /// closure rows, paired with `ẋ`: force then moment, in the world frame
    /// for spatial mechanisms), with minimum norm, plus the internal part
    /// of `preload`: `τ = Aᵀ F + (I − A⁺A) τ_0`. By virtual work,
    /// `τ · q̇_a = F · ẋ` on every motion that keeps the loop closed, and
    /// the preload does no work. Pass zero for no preload.
    pub fn torques(&self, wrench: &SVector<T, K>, preload: &SVector<T, NA>) -> SVector<T, NA> {
        self.admissible_jacobian.transpose() * wrench + self.internal * preload
    }
}
