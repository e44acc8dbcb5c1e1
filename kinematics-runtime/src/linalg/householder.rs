//! The Householder reflector `H = I − β v vᵀ`, which maps the entries of a
//! column onto `α e₁`: formed and applied once here for every QR in this
//! module. The QRs differ only in which entries of a column a reflector
//! acts on, which is a [`Rows`]: a contiguous run summed four ways at once
//! (the dense QR's long columns), a contiguous run summed in order, whole
//! or from the pivot on (the short blocks of a closure matrix, where four
//! partial sums cost more than they save), or rows gathered from across the
//! blocks (the reduced system of the block QR).

use nalgebra::RealField;

/// Which entries of a column a reflector acts on, and how their dot
/// products are summed.
pub(super) trait Rows {
    /// Where, among the entries, the reflector's first entry (`v₁`, the
    /// pivot) is.
    fn head(&self) -> usize;

    /// `Σ aᵢ bᵢ` over the entries.
    fn dot<T: RealField + Copy>(&self, a: &[T], b: &[T]) -> T;

    /// `x ← x − f v` on the entries.
    fn sub_scaled<T: RealField + Copy>(&self, f: T, v: &[T], x: &mut [T]);
}

/// All entries of a contiguous run, summed in four independent partial
/// sums so that the additions pipeline instead of waiting on each other.
pub(super) struct Dense;

impl Rows for Dense {
    fn head(&self) -> usize {
        0
    }

    #[inline]
    fn dot<T: RealField + Copy>(&self, a: &[T], b: &[T]) -> T {
        let n = a.len().min(b.len());
        let (a, b) = (&a[..n], &b[..n]);
        let mut acc = [T::zero(); 4];
        let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
        let (ra, rb) = (a4.remainder(), b4.remainder());
        for (x, y) in a4.zip(b4) {
            for i in 0..4 {
                acc[i] += x[i] * y[i];
            }
        }
        let tail = ra.iter().zip(rb).fold(T::zero(), |s, (x, y)| s + *x * *y);
        (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
    }

    #[inline]
    fn sub_scaled<T: RealField + Copy>(&self, f: T, v: &[T], x: &mut [T]) {
        for (xi, vi) in x.iter_mut().zip(v) {
            *xi += -f * *vi;
        }
    }
}

/// All entries of a contiguous run, summed in order, with the pivot at
/// `head`: a block of a closure matrix while its reflector is formed and
/// applied to the other columns of the block, when `v` is zero above the
/// pivot (a whole fixed-size block: its loops have constant bounds).
pub(super) struct Plain {
    /// The pivot's place in the run.
    pub(super) head: usize,
}

impl Rows for Plain {
    fn head(&self) -> usize {
        self.head
    }

    #[inline]
    fn dot<T: RealField + Copy>(&self, a: &[T], b: &[T]) -> T {
        a.iter().zip(b).fold(T::zero(), |s, (x, y)| s + *x * *y)
    }

    #[inline]
    fn sub_scaled<T: RealField + Copy>(&self, f: T, v: &[T], x: &mut [T]) {
        for (xi, vi) in x.iter_mut().zip(v) {
            *xi -= f * *vi;
        }
    }
}

/// The entries of a contiguous run from `head` (the pivot) on, summed in
/// order: a stored block, whose entries above the pivot hold `R`, applied
/// to a right-hand side.
pub(super) struct Tail {
    /// The pivot's place in the run.
    pub(super) head: usize,
}

impl Rows for Tail {
    fn head(&self) -> usize {
        self.head
    }

    #[inline]
    #[allow(clippy::indexing_slicing)]
    fn dot<T: RealField + Copy>(&self, a: &[T], b: &[T]) -> T {
        // Indexed, not zipped from an offset: on a fixed-size block the
        // bounds are then known, and nothing is checked at run time.
        let mut d = T::zero();
        for i in self.head..a.len().min(b.len()) {
            d += a[i] * b[i];
        }
        d
    }

    #[inline]
    #[allow(clippy::indexing_slicing)]
    fn sub_scaled<T: RealField + Copy>(&self, f: T, v: &[T], x: &mut [T]) {
        for i in self.head..v.len().min(x.len()) {
            x[i] -= f * v[i];
        }
    }
}

/// The entries at the given rows of a whole column, in that order, the
/// first of them the pivot.
pub(super) struct Gathered<'a>(pub(super) &'a [usize]);

impl Rows for Gathered<'_> {
    fn head(&self) -> usize {
        self.0.first().copied().unwrap_or(usize::MAX)
    }

    #[inline]
    fn dot<T: RealField + Copy>(&self, a: &[T], b: &[T]) -> T {
        let mut d = T::zero();
        for &i in self.0 {
            if let (Some(&ai), Some(&bi)) = (a.get(i), b.get(i)) {
                d += ai * bi;
            }
        }
        d
    }

    #[inline]
    fn sub_scaled<T: RealField + Copy>(&self, f: T, v: &[T], x: &mut [T]) {
        for &i in self.0 {
            if let (Some(&vi), Some(xi)) = (v.get(i), x.get_mut(i)) {
                *xi -= f * vi;
            }
        }
    }
}

/// A reflector formed in place: `v` holds its vector, and the reflected
/// column is `α e₁` on the entries.
#[derive(Clone, Copy, Debug)]
pub(super) struct Reflector<T> {
    /// The column's value at the pivot after the reflection, `∓‖x‖`
    /// (opposite in sign to the pivot entry, so that `v₁` does not cancel).
    pub(super) alpha: T,
    /// `2 / vᵀv`.
    pub(super) beta: T,
}

impl<T: RealField + Copy> Reflector<T> {
    /// Turns the entries `rows` of `x` into the reflector's `v`
    /// (`v = x − α e₁`), or leaves them and returns `None` when they are
    /// all zero (no reflection is needed) or the pivot is not among them.
    #[inline]
    pub(super) fn form(rows: &impl Rows, x: &mut [T]) -> Option<Self> {
        let norm = crate::scalar::sqrt(rows.dot(x, x));
        if norm == T::zero() {
            return None;
        }
        let head = x.get_mut(rows.head())?;
        let alpha = if *head > T::zero() { -norm } else { norm };
        *head -= alpha;
        let beta = (T::one() + T::one()) / rows.dot(x, x);
        Some(Reflector { alpha, beta })
    }

    /// `x ← (I − β v vᵀ) x` on the entries `rows`, for the reflector whose
    /// vector `v` is.
    #[inline]
    pub(super) fn apply(beta: T, rows: &impl Rows, v: &[T], x: &mut [T]) {
        let f = beta * rows.dot(v, x);
        rows.sub_scaled(f, v, x);
    }
}
