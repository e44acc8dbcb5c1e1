// The benchmarked mechanisms, as the examples declare them (`tests/fixtures`):
// the well-conditioned 3-RPR, the 6-UPS Stewart-Gough platform and the 6-RUS
// head, with the examples' geometry.
#![allow(dead_code, unused_imports)]

use fixtures::{six_rus, stewart, three_rpr};

pub(crate) use six_rus::{
    HOME_HEIGHT, SixRus, level as six_rus_level, params as six_rus_params, seed as six_rus_seed,
};
pub(crate) use stewart::{Stewart, StewartParams, Ups, UpsParams, params as stewart_params};
pub(crate) use three_rpr::{
    Rpr, RprParams, ThreeRpr, ThreeRprParams, general_params as rpr_params,
};
