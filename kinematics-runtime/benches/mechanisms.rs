// The benchmarked mechanisms, as the examples declare them: the
// well-conditioned 3-RPR and the 6-UPS Stewart-Gough platform, with the
// examples' geometry.
#![allow(dead_code, unused_imports)]

#[path = "../../examples/three_rpr/legs.rs"]
mod three_rpr;

#[path = "../../examples/stewart/mechanism.rs"]
mod stewart;

pub(crate) use stewart::{Stewart, StewartParams, Ups, UpsParams, params as stewart_params};
pub(crate) use three_rpr::{
    Rpr, RprParams, ThreeRpr, ThreeRprParams, general_params as rpr_params,
};
