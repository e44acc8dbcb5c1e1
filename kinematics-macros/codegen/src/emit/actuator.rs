//! A leg's actuator at a platform pose, written out (docs/math.md,
//! "Task-space forward kinematics"): `Leg::actuator` for a chain whose
//! closed form was recognised, the runtime's `LegInverse::actuator` with
//! the chain's constants folded in.
//!
//! The runtime's version multiplies by the leg's axes, identity rotations
//! and zero offsets as general vectors and matrices, which under IEEE
//! arithmetic the compiler may not drop (`x · 0` and `x + 0` are not `0` and
//! `x` for every `x`). Written out on the expression graph, they fold: a
//! planar R-P-R leg's strut is a few products of the pose's coordinates.
//!
//! Constants that take a sine or cosine of a parameter (a motor frame
//! turned by a parameter angle) are read from the `LegInverse` the
//! mechanism builds once per solve instead of being taken again at every
//! evaluation; so are, through the runtime, a swing's group and its
//! declared mode, which only the rarer legs with such a mode need. What
//! the closed form decides (which of two roots, out of reach) stays in the
//! runtime's functions: [`slide_roots`], [`Across::turns_to_distance`],
//! [`pick`], [`pick_length`].
//!
//! [`slide_roots`]: ../../../kinematics_runtime/closed_form/fn.slide_roots.html
//! [`Across::turns_to_distance`]: ../../../kinematics_runtime/closed_form/struct.Across.html
//! [`pick`]: ../../../kinematics_runtime/closed_form/fn.pick.html
//! [`pick_length`]: ../../../kinematics_runtime/closed_form/fn.pick_length.html

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

use crate::expr::{ExprId, Graph, Node};
use crate::model::{Axis, Element, JointKind, Model, Space};

/// What the closed form's recognition found, as the actuator needs it.
pub(crate) struct Shape<'a> {
    /// The constants before the first joint.
    pub(crate) base: &'a [&'a Element],
    /// The constants after the wrist's last joint; `None` without a wrist.
    pub(crate) end: Option<&'a [&'a Element]>,
    pub(crate) placement: Placing<'a>,
    /// The joint that sets the distance the placement reaches.
    pub(crate) distance_joint: usize,
}

/// The placement, by its constants.
pub(crate) enum Placing<'a> {
    /// The prismatic joint along `axis`, then `offset` to the placed point.
    Slide {
        axis: Axis,
        offset: &'a [&'a Element],
    },
    /// The first joint (`lead`, about or along `axis`), `offset` to the
    /// group, then the `rod` from it to the placed point.
    Swing {
        lead: JointKind,
        axis: Axis,
        offset: &'a [&'a Element],
        rod: &'a [&'a Element],
    },
}

type V = [ExprId; 3];
/// Row by row.
type M = [[ExprId; 3]; 3];

/// One statement of the function, in order.
enum Stmt {
    /// `let name = <node>;`
    Let(Ident, ExprId),
    /// Tokens as they are: the runtime's decisions.
    Raw(TokenStream),
}

/// The function being written: its graph, its inputs and its statements.
struct Code<'m> {
    g: Graph,
    model: &'m Model,
    /// Input `i`'s tokens, an atom (`position.x`, `s`, `inverse_scale`).
    inputs: Vec<TokenStream>,
    stmts: Vec<Stmt>,
    na: &'m TokenStream,
}

/// The `fn actuator` of the `Leg` impl for a leg of `shape`.
pub(crate) fn emit(model: &Model, shape: &Shape<'_>, na: &TokenStream) -> TokenStream {
    let krate = &model.krate;
    let cf = quote!(#krate::closed_form);
    let mut c = Code {
        g: Graph::default(),
        model,
        inputs: Vec::new(),
        stmts: Vec::new(),
        na,
    };
    // The end frame.
    let (p, r): (V, M) = match model.space {
        Space::Spatial => {
            let p = [quote!(x), quote!(y), quote!(z)].map(|f| c.input(quote!(position.#f)));
            let r = [0usize, 1, 2].map(|i| {
                [0usize, 1, 2].map(|j| {
                    let f = format_ident!("m{}{}", i + 1, j + 1);
                    c.input(quote!(rotation.#f))
                })
            });
            (p, r)
        }
        Space::Planar => {
            // A planar frame: (x, y, 0) and the rotation by φ about z.
            let (cos, sin) = (c.input(quote!(rotation.m11)), c.input(quote!(rotation.m21)));
            let (zero, one) = (c.g.zero(), c.g.one());
            let minus_sin = c.g.neg(sin);
            let p = [
                c.input(quote!(position.x)),
                c.input(quote!(position.y)),
                zero,
            ];
            (
                p,
                [[cos, minus_sin, zero], [sin, cos, zero], [zero, zero, one]],
            )
        }
    };
    // The constants, before any statement: which read the placement.
    let (b_r, b_t) = c.rigid(shape.base, &quote!(inverse.base));
    let end = shape.end.map(|e| c.rigid(e, &quote!(inverse.end)));
    // The offset to the placed point (slide) or to the group (swing), and
    // the swing's rod; whether either is read from the placement.
    let (variant, o, rod, reads_placement) = match &shape.placement {
        Placing::Slide { offset, .. } => {
            let before = c.inputs.len();
            let (_, o) = c.rigid(offset, &quote!(offset));
            let zero = c.g.zero();
            (quote!(Slide), o, [zero; 3], c.inputs.len() > before)
        }
        Placing::Swing { offset, rod, .. } => {
            let before = c.inputs.len();
            let (_, o) = c.rigid(offset, &quote!(offset));
            let (_, t) = c.rigid(rod, &quote!(rod));
            (quote!(Swing), o, t, c.inputs.len() > before)
        }
    };
    let distance = Literal::usize_unsuffixed(shape.distance_joint);
    c.raw(quote! {
        let _ = (params, inverse, rotation);
        let joint = joints.get(#distance)?;
    });
    if reads_placement {
        let fields = match &shape.placement {
            Placing::Slide { .. } => quote!(offset),
            Placing::Swing { .. } => quote!(offset, rod),
        };
        c.raw(quote! {
            let #cf::Placement::#variant { #fields, .. } = &inverse.placement else {
                return inverse.actuator(position, rotation, joints, seed);
            };
        });
    }
    // The placed point, in the end frame's base and in the placement's.
    // The lever `P − p = −R Eᵀ t_E`.
    let lever = match end {
        None => [c.g.zero(); 3],
        Some((e_r, e_t)) => {
            let e = c.mtv(&e_r, &e_t);
            let turned = c.mv(&r, &e);
            turned.map(|x| c.g.neg(x))
        }
    };
    let point = c.add3(&p, &lever);
    let from_base = c.sub3(&point, &b_t);
    let u = c.mtv(&b_r, &from_base);
    let u = c.bind3("u", &u);
    // v, then C, C', C'' and the Hessian's `κ m` from it.
    let (value, to, c1, curvature_m, m) = match &shape.placement {
        Placing::Slide { axis, .. } => {
            let a = c.constant3(axis);
            let along = c.dot(&a, &o);
            let oo = c.dot(&o, &o);
            let along2 = c.g.mul(along, along);
            let across = c.g.sub(oo, along2);
            let uu = c.dot(&u, &u);
            let (along, across, uu) = (
                c.bind("along", along),
                c.bind("across", across),
                c.bind("uu", uu),
            );
            let (along, across, uu) = (c.name(along), c.name(across), c.name(uu));
            c.raw(quote! {
                let s = #cf::pick_length(#cf::slide_roots(#along, #across, #uu), joint, seed)?;
            });
            let s = c.input(quote!(s));
            // D = s a + o, D' = a; C = 0.
            let sa = c.scale3(&a, s);
            let d = c.add3(&sa, &o);
            let m = c.dot(&d, &a);
            let aa = c.dot(&a, &a);
            let zero = c.g.zero();
            let curvature_m = c.g.neg(aa);
            (quote!(s), u, [zero; 3], curvature_m, m)
        }
        Placing::Swing { lead, axis, .. } => {
            let rod2 = c.dot(&rod, &rod);
            let rod2 = c.bind("rod2", rod2);
            let rod2_name = c.name(rod2);
            let k = c.constant3(axis);
            let u_vector = {
                let [x, y, z] = u.map(|e| c.name(e));
                quote!(#na::Vector3::new(#x, #y, #z))
            };
            match lead {
                JointKind::Revolute => {
                    // Subproblem 3 by its dot products.
                    let o_minus_u = c.sub3(&o, &u);
                    let along = c.dot(&k, &o_minus_u);
                    let ko = c.dot(&k, &o);
                    let k_ko = c.scale3(&k, ko);
                    let pp = c.sub3(&o, &k_ko);
                    let ku = c.dot(&k, &u);
                    let k_ku = c.scale3(&k, ku);
                    let qq = c.sub3(&u, &k_ku);
                    let parts = [
                        ("along", along),
                        ("p_across", c.dot(&pp, &pp)),
                        ("q_across", c.dot(&qq, &qq)),
                        ("p", c.dot(&o, &o)),
                        ("q", c.dot(&u, &u)),
                        ("cos", c.dot(&pp, &qq)),
                        ("sin", {
                            let x = c.cross(&pp, &qq);
                            c.dot(&k, &x)
                        }),
                    ];
                    let fields: Vec<TokenStream> = parts
                        .iter()
                        .map(|(field, id)| {
                            let id = c.bind(&format!("sp3_{field}"), *id);
                            let name = c.name(id);
                            let field = format_ident!("{}", field);
                            quote!(#field: #name)
                        })
                        .collect();
                    c.raw(quote! {
                        let mut pair = #cf::Across { #(#fields),* }.turns_to_distance(#rod2_name);
                        if let ::core::option::Option::Some(telling) = inverse.telling(joints) {
                            pair = inverse.turns_in_group_mode(&#u_vector, telling, pair);
                        }
                        let angle = #cf::pick(pair, joint, seed)?;
                        let value = #cf::on_seed_turn(angle, seed);
                    });
                    let (ca, sa) = (c.input(quote!(angle.cos)), c.input(quote!(angle.sin)));
                    // C = Rot(k, θ) o, C' = k × C, C'' = k × C'.
                    let rot = c.rodrigues(&k, ca, sa);
                    let cc = c.mv(&rot, &o);
                    let c1 = c.cross(&k, &cc);
                    let c2 = c.cross(&k, &c1);
                    let to = c.sub3(&u, &cc);
                    let m = c.dot(&to, &c1);
                    let c1c1 = c.dot(&c1, &c1);
                    let toc2 = c.dot(&to, &c2);
                    let curvature_m = c.g.sub(c1c1, toc2);
                    (quote!(value), to, c1, curvature_m, m)
                }
                JointKind::Prismatic => {
                    let w = c.sub3(&o, &u);
                    let along = c.dot(&k, &w);
                    let ww = c.dot(&w, &w);
                    let along2 = c.g.mul(along, along);
                    let across = c.g.sub(ww, along2);
                    let (along, across) = (c.bind("along", along), c.bind("across", across));
                    let (along, across) = (c.name(along), c.name(across));
                    c.raw(quote! {
                        let mut pair = #cf::slide_roots(#along, #across, #rod2_name);
                        if let ::core::option::Option::Some(telling) = inverse.telling(joints) {
                            pair = inverse.slides_in_group_mode(&#u_vector, telling, pair);
                        }
                        let s = #cf::pick_length(pair, joint, seed)?;
                    });
                    let s = c.input(quote!(s));
                    // C = o + s a, C' = a, C'' = 0.
                    let sa = c.scale3(&k, s);
                    let cc = c.add3(&o, &sa);
                    let to = c.sub3(&u, &cc);
                    let m = c.dot(&to, &k);
                    let curvature_m = c.dot(&k, &k);
                    (quote!(s), to, k, curvature_m, m)
                }
            }
        }
    };
    let m = c.bind("m", m);
    let m_name = c.name(m);
    c.raw(quote!(let inverse_scale = T::one() / #m_name;));
    let inverse_scale = c.input(quote!(inverse_scale));
    let scaled = c.scale3(&to, inverse_scale);
    let gradient = c.mv(&b_r, &scaled);
    let sweep = c.mv(&b_r, &c1);
    let curvature = c.g.mul(curvature_m, inverse_scale);
    let gradient = c.bind3("gradient", &gradient);
    let lever = c.bind3("lever", &lever);
    let sweep = c.bind3("sweep", &sweep);
    let curvature = c.bind("curvature", curvature);
    let vector = |c: &Code<'_>, v: &V| {
        let [x, y, z] = v.map(|e| c.name(e));
        quote!(#na::Vector3::new(#x, #y, #z))
    };
    let (gradient, lever, sweep) = (
        vector(&c, &gradient),
        vector(&c, &lever),
        vector(&c, &sweep),
    );
    let curvature = c.name(curvature);
    c.raw(quote! {
        #cf::Actuator::from_parts(#value, #gradient, #lever, #sweep, #curvature, inverse_scale)
    });
    let body = c.render();
    quote! {
        #[inline]
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::unreadable_literal,
            clippy::let_and_return,
            clippy::needless_borrow,
            unused_variables
        )]
        fn actuator<T: #na::RealField + Copy>(
            position: &#na::Vector3<T>,
            rotation: &#na::Matrix3<T>,
            params: &Self::Params<T>,
            inverse: &#cf::LegInverse<T>,
            joints: &[#krate::Joint],
            seed: T,
        ) -> ::core::option::Option<#cf::Actuator<T>> {
            #body
        }
    }
}

impl Code<'_> {
    fn input(&mut self, tokens: TokenStream) -> ExprId {
        let i = self.inputs.len();
        self.inputs.push(tokens);
        self.g.input(i)
    }

    fn raw(&mut self, tokens: TokenStream) {
        self.stmts.push(Stmt::Raw(tokens));
    }

    /// `let name = id;`, when `id` is not a leaf; the node either way.
    fn bind(&mut self, name: &str, id: ExprId) -> ExprId {
        if self.is_interior(id) {
            self.stmts.push(Stmt::Let(format_ident!("{}", name), id));
        }
        id
    }

    fn bind3(&mut self, name: &str, v: &V) -> V {
        let mut out = *v;
        for (axis, e) in ["x", "y", "z"].iter().zip(out.iter_mut()) {
            *e = self.bind(&format!("{name}_{axis}"), *e);
        }
        out
    }

    fn is_interior(&self, id: ExprId) -> bool {
        matches!(
            self.g.node(id),
            Node::Add(..)
                | Node::Sub(..)
                | Node::Mul(..)
                | Node::Neg(_)
                | Node::Sin(_)
                | Node::Cos(_)
        )
    }

    /// A node's tokens where it is used after its `let`: its name when
    /// bound, else the leaf itself.
    fn name(&self, id: ExprId) -> TokenStream {
        for stmt in self.stmts.iter().rev() {
            if let Stmt::Let(name, bound) = stmt
                && *bound == id
            {
                return quote!(#name);
            }
        }
        self.leaf(id)
    }

    fn leaf(&self, id: ExprId) -> TokenStream {
        let na = self.na;
        match self.g.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                if v == 0.0 {
                    quote!(#na::zero::<T>())
                } else if v == 1.0 {
                    quote!(#na::one::<T>())
                } else {
                    let lit = Literal::f64_unsuffixed(v);
                    quote!(#na::convert::<f64, T>(#lit))
                }
            }
            Node::Param(i) => {
                let p = &self.model.params[i as usize];
                quote!(params.#p)
            }
            Node::Input(i) => self.inputs[i as usize].clone(),
            // Only leaves are asked for.
            _ => quote!(::core::compile_error!(
                "kinematics: internal error, an actuator's node is not a leaf"
            )),
        }
    }

    fn constant3(&mut self, v: &Axis) -> V {
        v.map(|x| self.g.num(x))
    }

    fn dot(&mut self, a: &V, b: &V) -> ExprId {
        let terms: Vec<ExprId> = (0..3).map(|i| self.g.mul(a[i], b[i])).collect();
        self.g.sum(terms)
    }

    fn cross(&mut self, a: &V, b: &V) -> V {
        let mut out = [a[0]; 3];
        for (i, slot) in out.iter_mut().enumerate() {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let l = self.g.mul(a[j], b[k]);
            let r = self.g.mul(a[k], b[j]);
            *slot = self.g.sub(l, r);
        }
        out
    }

    fn add3(&mut self, a: &V, b: &V) -> V {
        [0, 1, 2].map(|i| self.g.add(a[i], b[i]))
    }

    fn sub3(&mut self, a: &V, b: &V) -> V {
        [0, 1, 2].map(|i| self.g.sub(a[i], b[i]))
    }

    fn scale3(&mut self, a: &V, k: ExprId) -> V {
        [0, 1, 2].map(|i| self.g.mul(a[i], k))
    }

    /// `m v`.
    fn mv(&mut self, m: &M, v: &V) -> V {
        [0, 1, 2].map(|i| self.dot(&m[i], v))
    }

    /// `mᵀ v`.
    fn mtv(&mut self, m: &M, v: &V) -> V {
        [0, 1, 2].map(|j| {
            let column = [m[0][j], m[1][j], m[2][j]];
            self.dot(&column, v)
        })
    }

    fn mm(&mut self, a: &M, b: &M) -> M {
        [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let column = [b[0][j], b[1][j], b[2][j]];
                self.dot(&a[i], &column)
            })
        })
    }

    /// `cos I + sin [k]× + (1 − cos) k kᵀ` for the unit `k`.
    fn rodrigues(&mut self, k: &V, cos: ExprId, sin: ExprId) -> M {
        let one = self.g.one();
        let v = self.g.sub(one, cos);
        let skew = [
            [None, Some((2, -1.0)), Some((1, 1.0))],
            [Some((2, 1.0)), None, Some((0, -1.0))],
            [Some((1, -1.0)), Some((0, 1.0)), None],
        ];
        [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| {
                let kk = self.g.mul(k[i], k[j]);
                let mut e = self.g.mul(v, kk);
                if i == j {
                    e = self.g.add(cos, e);
                }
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
    fn rigid(&mut self, elements: &[&Element], field: &TokenStream) -> (M, V) {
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

    fn has_trig(&self, id: ExprId) -> bool {
        let live = self.g.reachable(&[id]);
        self.g
            .ids()
            .any(|n| live[n.index()] && matches!(self.g.node(n), Node::Sin(_) | Node::Cos(_)))
    }

    /// The statements, each `let`'s shared subexpressions bound first as
    /// temporaries (`t0`, `t1`, …).
    fn render(&self) -> TokenStream {
        let roots: Vec<ExprId> = self
            .stmts
            .iter()
            .filter_map(|s| match s {
                Stmt::Let(_, id) => Some(*id),
                Stmt::Raw(_) => None,
            })
            .collect();
        let live = self.g.reachable(&roots);
        let mut uses = vec![0usize; self.g.len()];
        for id in self.g.ids().filter(|id| live[id.index()]) {
            for child in self.g.children(id) {
                uses[child.index()] += 1;
            }
        }
        // A node a `let` binds is used there too.
        for root in &roots {
            uses[root.index()] += 1;
        }
        let mut names: HashMap<ExprId, TokenStream> = HashMap::new();
        let mut temps = 0usize;
        let mut out = TokenStream::new();
        for stmt in &self.stmts {
            match stmt {
                Stmt::Raw(tokens) => out.extend(tokens.clone()),
                Stmt::Let(name, id) => {
                    // The shared nodes under it not yet bound, children first.
                    let mut shared = Vec::new();
                    let mut stack: Vec<ExprId> = self.g.children(*id).collect();
                    let mut seen = vec![false; self.g.len()];
                    while let Some(n) = stack.pop() {
                        if seen[n.index()] || names.contains_key(&n) || !self.is_interior(n) {
                            continue;
                        }
                        seen[n.index()] = true;
                        if uses[n.index()] >= 2 {
                            shared.push(n);
                        }
                        stack.extend(self.g.children(n));
                    }
                    shared.sort();
                    for n in shared {
                        let temp = format_ident!("t{}", temps);
                        temps += 1;
                        let e = self.inline(n, &names).0;
                        out.extend(quote!(let #temp = #e;));
                        names.insert(n, quote!(#temp));
                    }
                    let e = match names.get(id) {
                        Some(bound) => bound.clone(),
                        None => self.inline(*id, &names).0,
                    };
                    out.extend(quote!(let #name = #e;));
                    names.insert(*id, quote!(#name));
                }
            }
        }
        out
    }

    /// A node as an expression, with the fewest parentheses that keep the
    /// graph's order: `(tokens, precedence)`, loosest first.
    fn inline(&self, id: ExprId, names: &HashMap<ExprId, TokenStream>) -> (TokenStream, u8) {
        const SUM: u8 = 0;
        const PRODUCT: u8 = 1;
        const UNARY: u8 = 2;
        const ATOM: u8 = 3;
        if let Some(name) = names.get(&id) {
            return (name.clone(), ATOM);
        }
        let wrap = |id: ExprId, min: u8| {
            let (t, p) = self.inline(id, names);
            if p < min { quote!((#t)) } else { t }
        };
        match self.g.node(id) {
            Node::Add(a, b) => {
                let (a, b) = (wrap(a, SUM), wrap(b, PRODUCT));
                (quote!(#a + #b), SUM)
            }
            Node::Sub(a, b) => {
                let (a, b) = (wrap(a, SUM), wrap(b, PRODUCT));
                (quote!(#a - #b), SUM)
            }
            Node::Mul(a, b) => {
                let (a, b) = (wrap(a, PRODUCT), wrap(b, UNARY));
                (quote!(#a * #b), PRODUCT)
            }
            Node::Neg(a) => {
                let a = wrap(a, ATOM);
                (quote!(-#a), UNARY)
            }
            Node::Sin(a) => {
                let a = wrap(a, ATOM);
                (quote!(#a.sin()), ATOM)
            }
            Node::Cos(a) => {
                let a = wrap(a, ATOM);
                (quote!(#a.cos()), ATOM)
            }
            _ => (self.leaf(id), ATOM),
        }
    }
}
