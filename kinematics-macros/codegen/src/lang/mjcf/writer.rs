//! The statements of one leg, written token by token.

use proc_macro2::{Delimiter, TokenStream, TokenTree};

use super::reader::Reader;
use super::{Motion, Node};
use crate::lang::ast::Space;
use crate::lang::description::{group, identifier, number_tokens, numbers, punct, word};
use crate::lang::rigid::{self, Rigid};

/// Writes a leg's statements: constants gathered into one `frame(…)` (or,
/// planar, `translate` and `rotate`) before each joint.
pub(super) struct Writer<'r, 'a, 'i> {
    pub(super) reader: &'r Reader<'a, 'i>,
    pub(super) space: Space,
    /// What a planar mechanism's plane is turned by (`Model::plane`):
    /// every constant and axis is written turned.
    pub(super) turn: Rigid,
    pub(super) pending: Rigid,
    pub(super) out: TokenStream,
    /// The joints written, by name.
    pub(super) names: Vec<String>,
    /// Their values where the file draws the mechanism.
    pub(super) home: Vec<f64>,
}

/// Below this, a component of a unit vector or rotation is taken for zero
/// when a planar leg is checked: what `cos 90°` leaves in `f64`.
pub(super) const PLANAR: f64 = 1e-12;

impl Writer<'_, '_, '_> {
    pub(super) fn constant(&mut self, t: &Rigid) {
        let turned = self.turn.then(t).then(&self.turn.inverse());
        self.pending = self.pending.then(&turned);
    }

    /// The constants gathered since the last joint, as statements.
    pub(super) fn flush(&mut self, node: Node<'_, '_>) -> syn::Result<()> {
        let t = std::mem::replace(&mut self.pending, Rigid::IDENTITY);
        if t.is_identity() {
            return Ok(());
        }
        let at = self.reader.at;
        match self.space {
            Space::Spatial => {
                let q = rigid::quaternion(&t.r);
                let mut parts = TokenStream::new();
                parts.extend([word("xyz", at), punct('=', at), numbers(&t.p, at)]);
                parts.extend([
                    punct(',', at),
                    word("quat", at),
                    punct('=', at),
                    numbers(&q, at),
                ]);
                self.out.extend([
                    word("frame", at),
                    group(Delimiter::Parenthesis, parts, at),
                    punct(';', at),
                ]);
            }
            Space::Planar => {
                let r = &t.r;
                let flat = [r[0][2], r[1][2], r[2][0], r[2][1]]
                    .iter()
                    .all(|v| v.abs() <= PLANAR)
                    && r[2][2] > 0.0;
                if !flat {
                    return Err(self.reader.fail(
                        node,
                        "the chain leaves the plane of a planar mechanism here: a frame turns about an axis other than the plane's normal (z, or y or x when every hinge turns about it). Declare the mechanism `spatial`",
                    ));
                }
                self.out.extend([
                    word("translate", at),
                    numbers(&t.p[..2], at),
                    punct(';', at),
                ]);
                let angle = r[1][0].atan2(r[0][0]);
                if angle != 0.0 {
                    let mut args = TokenStream::new();
                    args.extend([word("z", at), punct(',', at)]);
                    args.extend(number_tokens(angle, at));
                    self.out.extend([
                        word("rotate", at),
                        group(Delimiter::Parenthesis, args, at),
                        punct(';', at),
                    ]);
                }
            }
        }
        Ok(())
    }

    /// A hinge (`revolute`) or slide (`prismatic`) joint.
    pub(super) fn joint(
        &mut self,
        name: &str,
        motion: Motion,
        axis: [f64; 3],
        active: bool,
        limits: Option<(f64, f64)>,
        node: Node<'_, '_>,
    ) -> syn::Result<()> {
        self.flush(node)?;
        let (written, axis) = (axis, self.turn.apply_rotation(axis));
        let at = self.reader.at;
        let ident = identifier(name, at).ok_or_else(|| {
            self.reader.fail(
                node,
                format!(
                    "joint `{name}` is not named as a Rust identifier is (letters, digits and `_`, not a keyword); rename it in the file"
                ),
            )
        })?;
        let (keyword, preposition) = match motion {
            Motion::Slide => ("prismatic", "along"),
            _ => ("revolute", "about"),
        };
        self.out.extend([
            word(keyword, at),
            TokenTree::Ident(ident),
            word(preposition, at),
        ]);
        let named = ["x", "y", "z"]
            .into_iter()
            .enumerate()
            .find(|(i, _)| axis[*i].abs() == 1.0);
        match (self.space, motion) {
            (Space::Planar, Motion::Slide) if axis[2].abs() <= PLANAR => {
                self.out.extend([numbers(&[axis[0], axis[1], 0.0], at)]);
            }
            (Space::Planar, Motion::Hinge)
                if axis[0].abs() <= PLANAR && axis[1].abs() <= PLANAR =>
            {
                if axis[2] < 0.0 {
                    self.out.extend([punct('-', at)]);
                }
                self.out.extend([word("z", at)]);
            }
            (Space::Planar, _) => {
                return Err(self.reader.fail(
                    node,
                    format!(
                        "joint `{name}` leaves the plane of a planar mechanism: its axis is {} {} {}; a planar mechanism's hinges all turn about z (or all about y, or all about x) and its slides move in their plane. Declare the mechanism `spatial`",
                        written[0], written[1], written[2]
                    ),
                ));
            }
            (Space::Spatial, _) => match named {
                Some((i, n)) => {
                    if axis[i] < 0.0 {
                        self.out.extend([punct('-', at)]);
                    }
                    self.out.extend([word(n, at)]);
                }
                None => self.out.extend([numbers(&axis, at)]),
            },
        }
        if active {
            self.out.extend([punct(',', at), word("active", at)]);
        }
        if let Some((lower, upper)) = limits {
            self.out.extend([
                punct(',', at),
                word("limits", at),
                numbers(&[lower, upper], at),
            ]);
        }
        self.out.extend([punct(';', at)]);
        self.names.push(name.to_owned());
        Ok(())
    }

    /// A spherical joint: passive revolute joints `name_x`, `name_y`,
    /// `name_z` about the moving axes (planar: `name_z` alone).
    pub(super) fn spherical(&mut self, name: &str, node: Node<'_, '_>) -> syn::Result<()> {
        let axes: &[(&str, [f64; 3])] = match self.space {
            Space::Planar => &[("z", [0.0, 0.0, 1.0])],
            Space::Spatial => &[
                ("x", [1.0, 0.0, 0.0]),
                ("y", [0.0, 1.0, 0.0]),
                ("z", [0.0, 0.0, 1.0]),
            ],
        };
        for (suffix, axis) in axes {
            // (About the plane's normal, turned back: `joint` turns it.)
            let axis = self.turn.inverse().apply_rotation(*axis);
            self.joint(
                &format!("{name}_{suffix}"),
                Motion::Hinge,
                axis,
                false,
                None,
                node,
            )?;
            self.home.push(0.0);
        }
        Ok(())
    }
}
