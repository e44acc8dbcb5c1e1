//! The body tree read as a mechanism: its base, its platform, the legs' paths
//! and where each ends, and the closure rows.

use proc_macro2::Ident;

use super::reader::Reader;
use super::writer::PLANAR;
use super::{
    Body, Constraint, Joint, Loop, MjcfLeg, MjcfMechanism, MjcfSource, Motion, Node, world_pose,
};
use crate::lang::ast::Space;
use crate::lang::description::identifier;
use crate::lang::rigid::{self, Rigid};

/// The file read: bodies, loops, and the checks and legs made of them.
pub(super) struct Model<'m, 'a, 'i> {
    pub(super) reader: &'m Reader<'a, 'i>,
    pub(super) bodies: &'m [Body<'a, 'i>],
    pub(super) loops: &'m [Loop<'a, 'i>],
}

/// A leg: the path of bodies from the base to its last one, `body`, and
/// how it ends on the platform; `node` is the element that makes it a leg
/// (the constraint, or the platform's body), where its errors point.
pub(super) struct LegPath<'a, 'i> {
    pub(super) body: usize,
    pub(super) path: Vec<usize>,
    pub(super) end: End,
    pub(super) node: Node<'a, 'i>,
}

/// A loop's two sides, the platform's first: each a body and the frame on
/// it that the loop joins.
type Sides = [(usize, Rigid); 2];

/// Where a leg ends on the platform.
pub(super) enum End {
    /// At the platform's own frame, on the tree (the platform's leg).
    Platform,
    /// At a point of the leg's last body, in its frame: the closure is the
    /// point's position.
    Point([f64; 3]),
    /// At the platform's frame through `frame` (a weld's), from the leg's
    /// last body.
    Welded(Rigid),
    /// At the platform's frame through a spherical joint at a point of the
    /// leg's last body, then the constant to the platform's frame.
    Spherical {
        point: [f64; 3],
        to_platform: Rigid,
        name: String,
    },
}

impl<'a, 'i> Model<'_, 'a, 'i> {
    pub(super) fn name(&self, body: usize) -> String {
        self.bodies[body].name.map_or_else(
            || {
                format!(
                    "(the unnamed body on line {})",
                    self.line(self.bodies[body].node)
                )
            },
            str::to_owned,
        )
    }

    pub(super) fn line(&self, node: Node<'_, '_>) -> u32 {
        self.reader.doc.text_pos_at(node.range().start).row
    }

    /// The bodies from below `base` down to `body`, or `None` if `base` is
    /// not above it.
    pub(super) fn path(&self, base: usize, body: usize) -> Option<Vec<usize>> {
        let mut path = Vec::new();
        let mut at = body;
        while at != base {
            path.push(at);
            at = self.bodies[at].parent?;
        }
        path.reverse();
        Some(path)
    }

    pub(super) fn joints_on<'p>(
        &'p self,
        path: &'p [usize],
    ) -> impl Iterator<Item = &'p Joint<'a, 'i>> + 'p {
        path.iter().flat_map(|&b| self.bodies[b].joints.iter())
    }

    pub(super) fn mechanism(
        &self,
        source: &MjcfSource,
        mechanism: &Ident,
        space: Space,
        actuated: &[(&str, Node<'_, '_>)],
    ) -> syn::Result<MjcfMechanism> {
        let base = match &source.base {
            Some(name) => self
                .reader
                .body_named(self.bodies, &name.value(), None, "base")?,
            None => 0,
        };
        let platform = self.platform(source)?;
        let ends = self.ends(base, platform)?;
        let at_one_point = ends.iter().all(|leg| matches!(leg.end, End::Point(_)));
        self.check_disjoint(&ends)?;
        let turn = self.plane(space, &ends);
        let legs = ends
            .iter()
            .enumerate()
            .map(|(i, leg)| self.leg(mechanism, i, leg, (space, &turn), actuated))
            .collect::<syn::Result<Vec<MjcfLeg>>>()?;
        self.check_actuated_on_legs(actuated, &ends, base, platform)?;
        let closure: &'static [&'static str] = match (space, at_one_point) {
            (Space::Planar, true) => &["x", "y"],
            (Space::Planar, false) => &["x", "y", "phi"],
            (Space::Spatial, true) => &["x", "y", "z"],
            (Space::Spatial, false) => &["x", "y", "z", "rx", "ry", "rz"],
        };
        Ok(MjcfMechanism { legs, closure })
    }

    /// The bodies from below `base` down to `body`, or an error at `node`
    /// saying that `what` is not below it.
    fn below(
        &self,
        base: usize,
        body: usize,
        what: &str,
        node: Node<'_, '_>,
    ) -> syn::Result<Vec<usize>> {
        self.path(base, body).ok_or_else(|| {
            self.reader.fail(
                node,
                format!(
                    "{what} `{}` is not below the base `{}` in the body tree",
                    self.name(body),
                    self.name(base)
                ),
            )
        })
    }

    /// Whether the platform floats on a free joint (else it hangs from the
    /// base by the joints of `platform_path`); an error if it does both or
    /// neither.
    fn floats(&self, platform: usize, platform_path: &[usize]) -> syn::Result<bool> {
        let node = self.bodies[platform].node;
        let free = self
            .joints_on(platform_path)
            .any(|j| j.motion == Motion::Free);
        let moving = self
            .joints_on(platform_path)
            .filter(|j| j.motion != Motion::Free)
            .count();
        if free && moving > 0 {
            return Err(self.reader.fail(
                node,
                "the platform floats on a free joint and also moves by the joints above it: give it one or the other",
            ));
        }
        if !free && moving == 0 {
            return Err(self.reader.fail(
                node,
                format!(
                    "the platform `{}` is fixed to the base: its loops leave nothing to move",
                    self.name(platform)
                ),
            ));
        }
        Ok(free)
    }

    /// Each loop's sides, the platform's first, and the one point of the
    /// platform they all join it at when they are all connects there (the
    /// closure is then that point's position).
    fn sides(&self, platform: usize) -> (Vec<Sides>, Option<[f64; 3]>) {
        let sides: Vec<Sides> = self
            .loops
            .iter()
            .map(|l| {
                if l.sides[1].0 == platform {
                    [l.sides[1], l.sides[0]]
                } else {
                    l.sides
                }
            })
            .collect();
        let first = sides[0][0].1.p;
        let scale = rigid::norm(&first).max(1.0);
        let at_one_point = self.loops.iter().all(|l| l.kind == Constraint::Connect)
            && sides.iter().all(|[(_, on_p), _]| {
                rigid::norm(&[
                    on_p.p[0] - first[0],
                    on_p.p[1] - first[1],
                    on_p.p[2] - first[2],
                ]) <= 1e-9 * scale
            });
        (sides, at_one_point.then_some(first))
    }

    /// The legs: the platform's own path when it hangs from the base, then
    /// the path to each loop's other body, each with where it ends.
    fn ends(&self, base: usize, platform: usize) -> syn::Result<Vec<LegPath<'a, 'i>>> {
        let platform_node = self.bodies[platform].node;
        let platform_path = self.below(base, platform, "the platform", platform_node)?;
        let free = self.floats(platform, &platform_path)?;
        let (sides, one_point) = self.sides(platform);
        let mut ends = Vec::new();
        if !free {
            ends.push(LegPath {
                body: platform,
                path: platform_path,
                end: one_point.map_or(End::Platform, End::Point),
                node: platform_node,
            });
        }
        for (l, [(_, on_platform), (leg_body, on_leg)]) in self.loops.iter().zip(&sides) {
            let path = self.below(base, *leg_body, "the constrained body", l.node)?;
            if let Some(j) = self.joints_on(&path).find(|j| j.motion == Motion::Free) {
                return Err(self.reader.fail(
                    j.node,
                    format!(
                        "a free joint on the leg to `{}`: a leg's joints are hinges, slides and balls",
                        self.name(*leg_body)
                    ),
                ));
            }
            let end = match (one_point, l.kind) {
                (Some(_), _) => End::Point(on_leg.p),
                (None, Constraint::Weld) => End::Welded(on_leg.then(&on_platform.inverse())),
                (None, Constraint::Connect) => {
                    self.spherical_end(l, platform, *leg_body, on_leg, on_platform)
                }
            };
            ends.push(LegPath {
                body: *leg_body,
                path,
                end,
                node: l.node,
            });
        }
        Ok(ends)
    }

    /// The end of a leg that a `connect` joins to the platform at a point
    /// off the other loops': a spherical joint there, whose zero is the
    /// platform turned as the file places it relative to the leg's body.
    fn spherical_end(
        &self,
        l: &Loop<'a, 'i>,
        platform: usize,
        leg_body: usize,
        on_leg: &Rigid,
        on_platform: &Rigid,
    ) -> End {
        let leg_world = world_pose(self.bodies, leg_body);
        let platform_world = world_pose(self.bodies, platform);
        let turn = Rigid::rotation(leg_world.inverse().then(&platform_world).r);
        let to_platform = turn.then(&Rigid::translation(on_platform.p.map(|v| -v)));
        let name = l
            .node
            .attribute("name")
            .filter(|n| identifier(n, self.reader.at).is_some())
            .unwrap_or("connect")
            .to_owned();
        End::Spherical {
            point: on_leg.p,
            to_platform,
            name,
        }
    }

    /// Each actuator drives a joint of a leg.
    fn check_actuated_on_legs(
        &self,
        actuated: &[(&str, Node<'_, '_>)],
        ends: &[LegPath<'a, 'i>],
        base: usize,
        platform: usize,
    ) -> syn::Result<()> {
        for (name, node) in actuated {
            let on_a_leg = ends
                .iter()
                .any(|leg| self.joints_on(&leg.path).any(|j| j.name == Some(name)));
            if !on_a_leg {
                return Err(self.reader.fail(
                    *node,
                    format!(
                        "it drives `{name}`, which is on no leg: the legs are the paths from the base `{}` to the platform `{}` and to the bodies constrained to it",
                        self.name(base),
                        self.name(platform)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The platform: the body named `platform = "…"`, else the one body
    /// every loop involves.
    pub(super) fn platform(&self, source: &MjcfSource) -> syn::Result<usize> {
        let reader = self.reader;
        if let Some(name) = &source.platform {
            let platform = reader.body_named(self.bodies, &name.value(), None, "platform")?;
            if let Some(l) = self
                .loops
                .iter()
                .find(|l| l.sides.iter().all(|(b, _)| *b != platform))
            {
                return Err(reader.fail(
                    l.node,
                    format!(
                        "it does not involve the platform `{}`: each loop of a parallel mechanism closes on its platform",
                        name.value()
                    ),
                ));
            }
            return Ok(platform);
        }
        // In every loop; of a single loop's two bodies, body2.
        let first = &self.loops[0];
        let common: Vec<usize> = [first.sides[1].0, first.sides[0].0]
            .into_iter()
            .filter(|&b| b != 0)
            .filter(|&b| {
                self.loops
                    .iter()
                    .all(|l| l.sides.iter().any(|(s, _)| *s == b))
            })
            .collect();
        common.first().copied().ok_or_else(|| {
            let described: Vec<String> = self
                .loops
                .iter()
                .map(|l| {
                    format!(
                        "line {}: `{}`–`{}`",
                        self.line(l.node),
                        self.name(l.sides[0].0),
                        self.name(l.sides[1].0)
                    )
                })
                .collect();
            syn::Error::new(
                reader.at,
                format!(
                    "in `{}`, no body other than the world is in every loop ({}), so the loops do not close on one platform: a parallel mechanism's constraints each join a leg to its platform",
                    reader.file,
                    described.join("; ")
                ),
            )
        })
    }

    /// The turn that takes a planar mechanism's plane to the leg language's
    /// `x`-`y` plane: none when its hinges turn about `z`; when they all
    /// turn about `y` (MuJoCo's habit), the one that takes `(x, z)` to
    /// `(x, y)` and `−y` to `z`; about `x`, the one that takes `(y, z)` to
    /// `(x, y)` and `x` to `z`.
    pub(super) fn plane(&self, space: Space, ends: &[LegPath<'_, '_>]) -> Rigid {
        if space == Space::Spatial {
            return Rigid::IDENTITY;
        }
        let hinges: Vec<[f64; 3]> = ends
            .iter()
            .flat_map(|leg| &leg.path)
            .flat_map(|&b| {
                let turned = world_pose(self.bodies, b);
                self.bodies[b]
                    .joints
                    .iter()
                    .filter(|j| j.motion == Motion::Hinge)
                    .map(move |j| turned.apply_rotation(j.axis))
            })
            .collect();
        let along = |k: usize| {
            !hinges.is_empty() && hinges.iter().all(|a| (a[k].abs() - 1.0).abs() <= PLANAR)
        };
        if along(1) {
            Rigid::rotation([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
        } else if along(0) && !along(2) {
            Rigid::rotation([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
        } else {
            Rigid::IDENTITY
        }
    }

    /// No joint is on two legs.
    pub(super) fn check_disjoint(&self, ends: &[LegPath<'_, '_>]) -> syn::Result<()> {
        for (i, leg_a) in ends.iter().enumerate() {
            for leg_b in &ends[i + 1..] {
                let shared = leg_a
                    .path
                    .iter()
                    .filter(|body| leg_b.path.contains(body))
                    .find_map(|&body| self.bodies[body].joints.first());
                if let Some(joint) = shared {
                    return Err(self.reader.fail(
                        joint.node,
                        format!(
                            "this joint is on the legs to both `{}` and `{}`: the legs of a parallel mechanism share no joint (join them with a constraint instead)",
                            self.name(leg_a.body),
                            self.name(leg_b.body)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}
