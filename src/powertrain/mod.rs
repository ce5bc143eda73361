//! The partners of a powertrain co-simulation, each an FMU of its own (docs/powertrain.md): a
//! heavy-truck diesel [`engine`], a longitudinal [`driver`] and the road layer [`road_fmu`] for
//! other people's vehicle models; [`curve`] holds their small CSV tables; [`systems`] the SSP
//! systems that ship with them.

pub mod curve;
pub mod driver;
pub mod engine;
pub mod road_fmu;
pub mod systems;
