//! Studies built on the models and the road layer: the pavement-load study
//! of "Dynamic load on pavement — numerical analysis" ([`pavement`],
//! docs/road-commands.md) and Mišún's obstacle runs ([`obstacle`], docs/obstacle.md).

pub mod obstacle;
pub mod pavement;
pub mod pavement_seeds;
