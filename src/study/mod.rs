//! Studies built on the models and the road layer: the pavement-load study
//! of "Dynamic load on pavement — numerical analysis" ([`pavement`],
//! docs/road-commands.md), Mišún's obstacle runs ([`obstacle`], docs/obstacle.md) and braking on
//! uneven roads ([`braking`], docs/braking.md).

pub mod braking;
pub mod obstacle;
pub mod pavement;
pub mod pavement_seeds;
