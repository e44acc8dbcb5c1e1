//! The geometry `Code` writes on the expression graph: vectors and
//! matrices of nodes, their products, Rodrigues' rotation, the
//! subproblems' first steps, and a chain's constants as a rigid transform.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::{Code, M, V};
use crate::expr::ExprId;
use crate::model::{Axis, Element};

impl Code<'_> {
    pub(crate) fn constant3(&mut self, v: &Axis) -> V {
        v.map(|x| self.g.num(x))
    }

    pub(crate) fn dot(&mut self, a: &V, b: &V) -> ExprId {
        let terms: Vec<ExprId> = (0..3).map(|i| self.g.mul(a[i], b[i])).collect();
        self.g.sum(terms)
    }

    pub(crate) fn cross(&mut self, a: &V, b: &V) -> V {
        let mut out = [a[0]; 3];
        for (i, slot) in out.iter_mut().enumerate() {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let l = self.g.mul(a[j], b[k]);
            let r = self.g.mul(a[k], b[j]);
            *slot = self.g.sub(l, r);
        }
        out
    }

    pub(crate) fn add3(&mut self, a: &V, b: &V) -> V {
        [0, 1, 2].map(|i| self.g.add(a[i], b[i]))
    }

    pub(crate) fn sub3(&mut self, a: &V, b: &V) -> V {
        [0, 1, 2].map(|i| self.g.sub(a[i], b[i]))
    }

    pub(crate) fn scale3(&mut self, a: &V, k: ExprId) -> V {
        [0, 1, 2].map(|i| self.g.mul(a[i], k))
    }

    /// Subproblem 1's two products for the turn about the unit `k` that
    /// takes `p` onto the direction of `q`: with `p⊥`, `q⊥` across `k`,
    /// `(p⊥·q⊥, k·(p⊥ × q⊥))`, the angle's cosine and sine times one
    /// length.
    pub(crate) fn turn_to(&mut self, k: &V, p: &V, q: &V) -> (ExprId, ExprId) {
        let kp = self.dot(k, p);
        let kq = self.dot(k, q);
        let along_p = self.scale3(k, kp);
        let along_q = self.scale3(k, kq);
        let pp = self.sub3(p, &along_p);
        let qq = self.sub3(q, &along_q);
        let x = self.dot(&pp, &qq);
        let cross = self.cross(&pp, &qq);
        let y = self.dot(k, &cross);
        (x, y)
    }

    /// Subproblem 3 for the turn about the unit `k` that puts `p` at a
    /// distance from `q`: the runtime's `closed_form::Across` of its dot
    /// products, each bound.
    pub(crate) fn across(&mut self, cf: &TokenStream, k: &V, p: &V, q: &V) -> TokenStream {
        let p_minus_q = self.sub3(p, q);
        let along = self.dot(k, &p_minus_q);
        let kp = self.dot(k, p);
        let k_kp = self.scale3(k, kp);
        let pp = self.sub3(p, &k_kp);
        let kq = self.dot(k, q);
        let k_kq = self.scale3(k, kq);
        let qq = self.sub3(q, &k_kq);
        let cross = self.cross(&pp, &qq);
        let parts = [
            ("along", along),
            ("p_across", self.dot(&pp, &pp)),
            ("q_across", self.dot(&qq, &qq)),
            ("p", self.dot(p, p)),
            ("q", self.dot(q, q)),
            ("cos", self.dot(&pp, &qq)),
            ("sin", self.dot(k, &cross)),
        ];
        let fields: Vec<TokenStream> = parts
            .iter()
            .map(|(field, id)| {
                let name = self.named(&format!("sp3_{field}"), *id);
                let field = format_ident!("{}", field);
                quote!(#field: #name)
            })
            .collect();
        quote!(#cf::Across { #(#fields),* })
    }

    /// The prismatic counterpart of subproblem 3, `‖s a + p‖ = d`: the
    /// runtime's `closed_form::slide_roots` arguments `along = a·p` and
    /// `across = ‖p‖² − along²`, bound, as tokens.
    pub(crate) fn slide(&mut self, a: &V, p: &V) -> (TokenStream, TokenStream) {
        let along = self.dot(a, p);
        let pp = self.dot(p, p);
        let along2 = self.g.mul(along, along);
        let across = self.g.sub(pp, along2);
        (self.named("along", along), self.named("across", across))
    }

    /// `m v`.
    pub(crate) fn mv(&mut self, m: &M, v: &V) -> V {
        [0, 1, 2].map(|i| self.dot(&m[i], v))
    }

    /// `mᵀ v`.
    pub(crate) fn mtv(&mut self, m: &M, v: &V) -> V {
        [0, 1, 2].map(|j| {
            let column = [m[0][j], m[1][j], m[2][j]];
            self.dot(&column, v)
        })
    }

    pub(crate) fn mm(&mut self, a: &M, b: &M) -> M {
        [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let column = [b[0][j], b[1][j], b[2][j]];
                self.dot(&a[i], &column)
            })
        })
    }

    /// `cos I + sin [k]× + (1 − cos) k kᵀ` for the unit `k`, each entry as
    /// `k_i k_j (1 − cos) + …` written so that a principal axis folds to
    /// exact ones and zeros: `k_i² + (1 − k_i²) cos` on the diagonal,
    /// `k_i k_j − k_i k_j cos ± k_l sin` off it.
    pub(crate) fn rodrigues(&mut self, k: &V, cos: ExprId, sin: ExprId) -> M {
        let one = self.g.one();
        let skew = [
            [None, Some((2, -1.0)), Some((1, 1.0))],
            [Some((2, 1.0)), None, Some((0, -1.0))],
            [Some((1, -1.0)), Some((0, 1.0)), None],
        ];
        [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let kk = self.g.mul(k[i], k[j]);
                let mut e = if i == j {
                    let rest = self.g.sub(one, kk);
                    let turned = self.g.mul(rest, cos);
                    self.g.add(kk, turned)
                } else {
                    let turned = self.g.mul(kk, cos);
                    self.g.sub(kk, turned)
                };
                if let Some((axis, sign)) = skew[i][j] {
                    let s = self.g.mul(sin, k[axis]);
                    e = if sign > 0.0 {
                        self.g.add(e, s)
                    } else {
                        self.g.sub(e, s)
                    };
                }
                e
            })
        })
    }

    /// Constants as a rotation and a translation (`x ↦ R x + t`), each
    /// entry written out, or read from `field` (a `Rigid` of the
    /// `LegInverse`) where it takes a sine or cosine of a parameter.
    pub(crate) fn rigid(&mut self, elements: &[&Element], field: &TokenStream) -> (M, V) {
        let (zero, one) = (self.g.zero(), self.g.one());
        let mut r = [[zero; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            row[i] = one;
        }
        let mut t = [zero; 3];
        for element in elements {
            match element {
                Element::Translate(d) => {
                    let d = [0, 1, 2].map(|i| crate::kin::constant(&mut self.g, &d[i]));
                    let turned = self.mv(&r, &d);
                    t = self.add3(&t, &turned);
                }
                Element::Rotate { axis, angle } => {
                    let a = crate::kin::constant(&mut self.g, angle);
                    let (cos, sin) = (self.g.cos(a), self.g.sin(a));
                    let k = self.constant3(axis);
                    let turn = self.rodrigues(&k, cos, sin);
                    r = self.mm(&r, &turn);
                }
                Element::Joint { .. } => {}
            }
        }
        for (i, row) in r.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                if self.has_trig(*e) {
                    let f = format_ident!("m{}{}", i + 1, j + 1);
                    *e = self.input(quote!(#field.rotation.#f));
                }
            }
        }
        for (e, f) in t.iter_mut().zip(["x", "y", "z"]) {
            if self.has_trig(*e) {
                let f = format_ident!("{}", f);
                *e = self.input(quote!(#field.translation.#f));
            }
        }
        (r, t)
    }
}
