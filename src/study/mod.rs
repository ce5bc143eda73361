//! Studies built on the models and the road layer: the pavement-load study
//! of MODELS.md §3 ([`pavement`]).

pub mod pavement;
