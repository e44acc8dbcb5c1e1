//! Each leg written out as the leg language's statements.

use proc_macro2::{Ident, TokenStream};

use super::tree::{End, LegPath, Model};
use super::writer::Writer;
use super::{Joint, MjcfLeg, Motion, Node};
use crate::lang::ast::Space;
use crate::lang::description::identifier;
use crate::lang::rigid::{self, Rigid};

impl<'a, 'i> Model<'_, 'a, 'i> {
    /// Leg `index` of `mechanism`: its statements from the base along its
    /// path, ending as its end says, and its joints' home values.
    pub(super) fn leg(
        &self,
        mechanism: &Ident,
        index: usize,
        leg: &LegPath<'a, 'i>,
        (space, turn): (Space, &Rigid),
        actuated: &[(&str, Node<'_, '_>)],
    ) -> syn::Result<MjcfLeg> {
        if self.joints_on(&leg.path).next().is_none() {
            return Err(self.reader.fail(
                leg.node,
                format!(
                    "the leg to `{}` has no joints: the body is fixed to the base",
                    self.name(leg.body)
                ),
            ));
        }
        let mut w = Writer {
            reader: self.reader,
            space,
            turn: *turn,
            pending: Rigid::IDENTITY,
            out: TokenStream::new(),
            names: Vec::new(),
            home: Vec::new(),
        };
        for &b in &leg.path {
            w.constant(&self.bodies[b].place);
            for joint in &self.bodies[b].joints {
                let active = joint
                    .name
                    .is_some_and(|n| actuated.iter().any(|(a, _)| *a == n));
                write_joint(&mut w, joint, active)?;
            }
        }
        match &leg.end {
            End::Platform => {}
            End::Point(p) => w.constant(&Rigid::translation(*p)),
            End::Welded(frame) => w.constant(frame),
            End::Spherical {
                point,
                to_platform,
                name,
            } => {
                w.constant(&Rigid::translation(*point));
                w.spherical(name, leg.node)?;
                w.constant(to_platform);
            }
        }
        w.flush(leg.node)?;
        Ok(MjcfLeg {
            name: leg_type_name(mechanism, self.bodies[leg.body].name, index),
            doc: self.leg_doc(mechanism, index, leg),
            statements: w.out,
            home: w.home,
        })
    }

    /// What leg `index` is, for its doc comment.
    fn leg_doc(&self, mechanism: &Ident, index: usize, leg: &LegPath<'_, '_>) -> String {
        let names = leg
            .path
            .iter()
            .map(|&b| format!("`{}`", self.name(b)))
            .collect::<Vec<_>>()
            .join(" → ");
        format!(
            "Leg {index} of `{mechanism}`, read from `{}`: the bodies {names}{}.",
            self.reader.file,
            match leg.end {
                End::Platform => ", ending at the platform's frame",
                End::Point(_) => ", ending at the point its loop joins",
                End::Welded(_) => ", welded to the platform",
                End::Spherical { .. } => ", joined to the platform by a spherical joint",
            }
        )
    }
}

/// One joint of a leg's body, `active` if an actuator drives it: a hinge
/// turned by `q − ref` about its axis through its `pos`, a slide moved by
/// `q − ref`, a ball as a spherical joint at its `pos`.
fn write_joint(w: &mut Writer<'_, '_, '_>, joint: &Joint<'_, '_>, active: bool) -> syn::Result<()> {
    let name = match joint.name {
        Some(name) => name.to_owned(),
        None => format!("joint{}", w.names.len()),
    };
    match joint.motion {
        Motion::Hinge => {
            let about = rigid::about(joint.axis, -joint.reference);
            w.constant(&Rigid::translation(joint.pos).then(&Rigid::rotation(about)));
            w.joint(
                &name,
                Motion::Hinge,
                joint.axis,
                active,
                joint.range,
                joint.node,
            )?;
            w.home.push(joint.reference);
            w.constant(&Rigid::translation(joint.pos.map(|v| -v)));
        }
        Motion::Slide => {
            w.constant(&Rigid::translation(
                joint.axis.map(|v| -v * joint.reference),
            ));
            w.joint(
                &name,
                Motion::Slide,
                joint.axis,
                active,
                joint.range,
                joint.node,
            )?;
            w.home.push(joint.reference);
        }
        Motion::Ball if w.space == Space::Planar => {
            return Err(w.reader.fail(
                joint.node,
                "a ball joint leaves the plane of a planar mechanism. Declare the mechanism `spatial`",
            ));
        }
        Motion::Ball => {
            w.constant(&Rigid::translation(joint.pos));
            w.spherical(&name, joint.node)?;
            w.constant(&Rigid::translation(joint.pos.map(|v| -v)));
        }
        Motion::Free => {
            // (`Model::ends` refuses a free joint on a leg first.)
            return Err(w.reader.fail(joint.node, "a free joint on a leg"));
        }
    }
    Ok(())
}

/// `{Mechanism}{Body}` in upper camel case, or `{Mechanism}Leg{index}`
/// when the body's name does not make an identifier.
pub(super) fn leg_type_name(mechanism: &Ident, body: Option<&str>, index: usize) -> Ident {
    let camel = body.map(|b| {
        b.split(|c: char| !c.is_ascii_alphanumeric())
            .map(|part| {
                let mut chars = part.chars();
                chars.next().map_or_else(String::new, |c| {
                    c.to_ascii_uppercase().to_string() + chars.as_str()
                })
            })
            .collect::<String>()
    });
    let at = mechanism.span();
    camel
        .filter(|c| !c.is_empty() && !c.starts_with(|c: char| c.is_ascii_digit()))
        .and_then(|c| identifier(&format!("{mechanism}{c}"), at))
        .unwrap_or_else(|| Ident::new(&format!("{mechanism}Leg{index}"), at))
}
