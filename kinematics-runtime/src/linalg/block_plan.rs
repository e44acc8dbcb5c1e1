//! Where the block QR puts things, from a closure matrix's structure alone:
//! a compile-time constant of each structure.

/// Where the factorisation puts things, from the structure alone.
#[derive(Clone, Copy, Debug)]
pub(super) struct Plan<const R: usize, const C: usize> {
    /// The row of each column's diagonal entry.
    pub(super) pivot: [usize; C],
    /// The rows of the reduced system, in pivot order (the first `n_reduced`).
    pub(super) reduced: [usize; R],
    /// How many rows the reduced system has.
    pub(super) n_reduced: usize,
    /// The parity of the column-to-pivot-row permutation.
    pub(super) odd: bool,
}

/// The [`Plan`] of `counts` columns per block and `K`-row blocks. The
/// structure must fit the matrix, `Σ counts = C` and `K (blocks − 1) = R`
/// (one block: any `R`), or the constant fails to evaluate: a compile error
/// where the factorisation is instantiated.
pub(super) const fn plan<const K: usize, const R: usize, const C: usize>(
    counts: &[usize],
) -> Plan<R, C> {
    let mut total = 0;
    let mut b = 0;
    while b < counts.len() {
        total += counts[b];
        b += 1;
    }
    assert!(
        total == C,
        "the blocks' columns do not add up to the matrix's"
    );
    assert!(
        counts.len() <= 1 || K * (counts.len() - 1) == R,
        "the row blocks do not add up to the matrix's rows"
    );
    let mut pivot = [0; C];
    let mut reduced = [0; R];
    let mut n_reduced = 0;
    let first = if counts.is_empty() || counts[0] > C {
        C
    } else {
        counts[0]
    };
    let mut start = first;
    let mut b = 1;
    while b < counts.len() {
        let top = (b - 1) * K;
        let mut k = 0;
        while k < counts[b] {
            if start + k < C {
                // Columns past the block's rows have no pivot of their own:
                // their diagonal stays zero, and the last row stands in.
                pivot[start + k] = top + if k < K { k } else { K - 1 };
            }
            k += 1;
        }
        let mut i = counts[b];
        while i < K {
            if n_reduced < R {
                reduced[n_reduced] = top + i;
                n_reduced += 1;
            }
            i += 1;
        }
        start += counts[b];
        b += 1;
    }
    if counts.len() <= 1 {
        // One leg: the reduced system is all of B_p.
        while n_reduced < R {
            reduced[n_reduced] = n_reduced;
            n_reduced += 1;
        }
    }
    let mut k = 0;
    while k < first && k < n_reduced {
        pivot[k] = reduced[k];
        k += 1;
    }
    // Parity from the cycles of c -> pivot[c] (a permutation when B_p is
    // square and every leg fits its block; otherwise the sign is zero anyway).
    let mut seen = [false; C];
    let mut odd = false;
    let mut c = 0;
    while c < C {
        let mut at = c;
        let mut length = 0;
        while at < C && !seen[at] {
            seen[at] = true;
            length += 1;
            at = pivot[at];
        }
        if length > 0 && length % 2 == 0 {
            odd = !odd;
        }
        c += 1;
    }
    Plan {
        pivot,
        reduced,
        n_reduced,
        odd,
    }
}
