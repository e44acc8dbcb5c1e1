//! Rigid transforms in `f64`, for the description-file readers: placing a
//! file's bodies and frames at expansion, so that what is constant is
//! written out as one `frame(…)`.

/// `x ↦ r x + p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rigid {
    /// The rotation, rows first.
    pub(crate) r: [[f64; 3]; 3],
    /// The translation.
    pub(crate) p: [f64; 3],
}

const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

impl Rigid {
    /// No motion.
    pub(crate) const IDENTITY: Rigid = Rigid {
        r: IDENTITY,
        p: [0.0; 3],
    };

    pub(crate) fn translation(p: [f64; 3]) -> Self {
        Rigid { r: IDENTITY, p }
    }

    pub(crate) fn rotation(r: [[f64; 3]; 3]) -> Self {
        Rigid { r, p: [0.0; 3] }
    }

    /// `self` then `other` in `self`'s frame: `x ↦ self(other(x))`.
    pub(crate) fn then(&self, other: &Rigid) -> Rigid {
        Rigid {
            r: mul(&self.r, &other.r),
            p: add(self.apply_rotation(other.p), self.p),
        }
    }

    pub(crate) fn inverse(&self) -> Rigid {
        let rt = transpose(&self.r);
        let p = mul_vec(&rt, self.p).map(|v| -v);
        Rigid { r: rt, p }
    }

    pub(crate) fn apply(&self, x: [f64; 3]) -> [f64; 3] {
        add(self.apply_rotation(x), self.p)
    }

    pub(crate) fn apply_rotation(&self, x: [f64; 3]) -> [f64; 3] {
        mul_vec(&self.r, x)
    }

    pub(crate) fn is_identity(&self) -> bool {
        *self == Rigid::IDENTITY
    }
}

/// The rotation of the unit quaternion along `(w, x, y, z)` (normalised
/// here); `None` for the zero quaternion.
pub(crate) fn from_quaternion(q: [f64; 4]) -> Option<[[f64; 3]; 3]> {
    let n = norm(&q);
    if n.is_nan() || n <= 0.0 {
        return None;
    }
    let [w, x, y, z] = q.map(|v| v / n);
    Some([
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ])
}

/// The unit quaternion `(w, x, y, z)`, `w ≥ 0`, of the rotation `r`.
pub(crate) fn quaternion(r: &[[f64; 3]; 3]) -> [f64; 4] {
    // Shepperd: from the largest of the four squares, the others by
    // products, so that no component is taken from a small difference.
    let trace = r[0][0] + r[1][1] + r[2][2];
    let q = if trace >= r[0][0].max(r[1][1]).max(r[2][2]) {
        let s = 2.0 * (1.0 + trace).sqrt();
        [
            s / 4.0,
            (r[2][1] - r[1][2]) / s,
            (r[0][2] - r[2][0]) / s,
            (r[1][0] - r[0][1]) / s,
        ]
    } else if r[0][0] >= r[1][1] && r[0][0] >= r[2][2] {
        let s = 2.0 * (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt();
        [
            (r[2][1] - r[1][2]) / s,
            s / 4.0,
            (r[0][1] + r[1][0]) / s,
            (r[0][2] + r[2][0]) / s,
        ]
    } else if r[1][1] >= r[2][2] {
        let s = 2.0 * (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt();
        [
            (r[0][2] - r[2][0]) / s,
            (r[0][1] + r[1][0]) / s,
            s / 4.0,
            (r[1][2] + r[2][1]) / s,
        ]
    } else {
        let s = 2.0 * (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt();
        [
            (r[1][0] - r[0][1]) / s,
            (r[0][2] + r[2][0]) / s,
            (r[1][2] + r[2][1]) / s,
            s / 4.0,
        ]
    };
    let n = norm(&q);
    let sign = if q[0] < 0.0 { -1.0 } else { 1.0 };
    q.map(|v| sign * v / n)
}

/// The rotation by `angle` about the unit vector `axis`.
pub(crate) fn about(axis: [f64; 3], angle: f64) -> [[f64; 3]; 3] {
    let (s, c) = angle.sin_cos();
    let [x, y, z] = axis;
    let t = 1.0 - c;
    [
        [c + x * x * t, x * y * t - z * s, x * z * t + y * s],
        [y * x * t + z * s, c + y * y * t, y * z * t - x * s],
        [z * x * t - y * s, z * y * t + x * s, c + z * z * t],
    ]
}

/// The rotation whose columns are `x`, `y` and `z`.
pub(crate) fn from_columns(x: [f64; 3], y: [f64; 3], z: [f64; 3]) -> [[f64; 3]; 3] {
    [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
}

pub(crate) fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}

fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = a[j][i];
        }
    }
    out
}

fn mul_vec(a: &[[f64; 3]; 3], x: [f64; 3]) -> [f64; 3] {
    a.map(|row| row[0] * x[0] + row[1] * x[1] + row[2] * x[2])
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// `v` over its length; `None` for the zero vector.
pub(crate) fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(&v);
    (n > 0.0).then(|| v.map(|x| x / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> bool {
        (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() < 1e-15))
    }

    #[test]
    fn quaternions_round_trip_through_every_branch() {
        // Rotations whose largest square is each of w, x, y, z in turn.
        for (axis, angle) in [
            ([0.0, 0.0, 1.0], 0.3),
            ([1.0, 0.0, 0.0], 3.0),
            ([0.0, 1.0, 0.0], 3.0),
            ([0.0, 0.0, 1.0], 3.0),
            ([0.6, 0.0, 0.8], -2.5),
        ] {
            let r = about(axis, angle);
            let q = quaternion(&r);
            assert!(q[0] >= 0.0);
            assert!(close(&from_quaternion(q).unwrap(), &r), "{axis:?} {angle}");
        }
    }

    #[test]
    fn composing_then_inverting_is_the_identity() {
        let a = Rigid {
            r: about([0.0, 0.6, 0.8], 1.1),
            p: [0.1, -0.2, 0.3],
        };
        let b = Rigid {
            r: about([1.0, 0.0, 0.0], -0.4),
            p: [2.0, 0.5, -1.0],
        };
        let ab = a.then(&b);
        let x = [0.3, 0.7, -0.2];
        let direct = a.apply(b.apply(x));
        for (u, v) in ab.apply(x).iter().zip(direct) {
            assert!((u - v).abs() < 1e-15);
        }
        let back = ab.then(&ab.inverse());
        assert!(close(&back.r, &IDENTITY));
        assert!(back.p.iter().all(|v| v.abs() < 1e-15));
        assert!(from_quaternion([0.0; 4]).is_none());
    }
}
