//! What closes the loops (`<equality>`: `<connect>`, `<weld>`) and what
//! drives the joints (`<actuator>`).

use super::reader::Reader;
use super::{Body, Constraint, Loop, Motion, Node, world_pose};
use crate::lang::rigid::{self, Rigid};

impl<'a, 'i> Reader<'a, 'i> {
    /// The `<connect>` and `<weld>` constraints, with the frames that
    /// coincide on each side.
    pub(super) fn loops(&self, bodies: &[Body<'a, 'i>]) -> syn::Result<Vec<Loop<'a, 'i>>> {
        let mut loops = Vec::new();
        for node in self.section("equality") {
            let kind = match node.tag_name().name() {
                "connect" => Constraint::Connect,
                "weld" => Constraint::Weld,
                tag @ ("joint" | "tendon" | "flex" | "distance") => {
                    return Err(self.fail(
                        node,
                        format!(
                            "a <{tag}> equality couples {tag}s, which a mechanism's loops do not: its loops are <connect> and <weld> constraints between bodies"
                        ),
                    ));
                }
                _ => continue,
            };
            if node.attribute("active") == Some("false") {
                continue;
            }
            let sides = if let Some(site1) = node.attribute("site1") {
                let Some(site2) = node.attribute("site2") else {
                    return Err(self.fail(node, "it names site1 but no site2"));
                };
                let (a, at_a) = self.site_named(bodies, site1, node)?;
                let (b, at_b) = self.site_named(bodies, site2, node)?;
                [(a, at_a), (b, at_b)]
            } else {
                let Some(body1) = node.attribute("body1") else {
                    return Err(self.fail(node, "it names no body1 (or site1 and site2)"));
                };
                let a = self.body_named(bodies, body1, Some(node), "body1")?;
                let b = match node.attribute("body2") {
                    Some(name) => self.body_named(bodies, name, Some(node), "body2")?,
                    None => 0,
                };
                // Where the file places the two bodies: `b` in `a`'s frame.
                let a_to_b = world_pose(bodies, a).inverse().then(&world_pose(bodies, b));
                match kind {
                    Constraint::Connect => {
                        // The anchor on body1, and the point of body2 that
                        // coincides with it where the file places them.
                        let anchor = self.numbers::<3>(node, "anchor")?.unwrap_or([0.0; 3]);
                        let on_b = a_to_b.inverse().apply(anchor);
                        [
                            (a, Rigid::translation(anchor)),
                            (b, Rigid::translation(on_b)),
                        ]
                    }
                    Constraint::Weld => {
                        // body2's frame in body1's: `relpose`, unless its
                        // quaternion is zero (MuJoCo's default), else where
                        // the file places them.
                        let relpose = self.numbers::<7>(node, "relpose")?.and_then(|v| {
                            let r = rigid::from_quaternion([v[3], v[4], v[5], v[6]])?;
                            Some(Rigid {
                                r,
                                p: [v[0], v[1], v[2]],
                            })
                        });
                        [(a, relpose.unwrap_or(a_to_b)), (b, Rigid::IDENTITY)]
                    }
                }
            };
            if sides[0].0 == sides[1].0 {
                return Err(self.fail(node, "it constrains a body to itself"));
            }
            loops.push(Loop { kind, node, sides });
        }
        if loops.is_empty() {
            return Err(syn::Error::new(
                self.at,
                format!(
                    "`{}` closes no loop: a mechanism's loops are <equality> <connect> or <weld> constraints between bodies",
                    self.file
                ),
            ));
        }
        Ok(loops)
    }

    /// The joints an `<actuator>` drives, by name, with the actuator.
    pub(super) fn actuated(
        &self,
        bodies: &[Body<'a, 'i>],
    ) -> syn::Result<Vec<(&'a str, Node<'a, 'i>)>> {
        let mut actuated = Vec::new();
        for node in self.section("actuator") {
            let joint = node
                .attribute("joint")
                .or_else(|| node.attribute("jointinparent"));
            let Some(name) = joint else {
                let what = ["tendon", "site", "body", "cranksite"]
                    .into_iter()
                    .find(|a| node.attribute(*a).is_some())
                    .unwrap_or("nothing");
                return Err(self.fail(
                    node,
                    format!(
                        "it drives a {what}, not a joint: a mechanism's actuators drive its joints"
                    ),
                ));
            };
            let joint = bodies
                .iter()
                .flat_map(|b| &b.joints)
                .find(|j| j.name == Some(name));
            match joint {
                None => {
                    return Err(
                        self.fail(node, format!("it drives `{name}`, which no joint is named"))
                    );
                }
                Some(j) if matches!(j.motion, Motion::Ball | Motion::Free) => {
                    return Err(self.fail(
                        node,
                        format!(
                            "it drives `{name}`, a joint of several degrees of freedom: an actuated joint is a hinge or a slide"
                        ),
                    ));
                }
                Some(_) => actuated.push((name, node)),
            }
        }
        if actuated.is_empty() {
            return Err(syn::Error::new(
                self.at,
                format!(
                    "`{}` has no <actuator> that drives a joint: the actuators say which joints are active",
                    self.file
                ),
            ));
        }
        Ok(actuated)
    }
}
