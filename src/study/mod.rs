//! Studies built on the models and the road layer: the pavement-load study
//! of MODELS.md §3 ([`pavement`]) and Mišún's obstacle runs of MODELS.md §2
//! ([`obstacle`]).

pub mod obstacle;
pub mod pavement;
