//! The models this library serves. fmi2Instantiate picks one by GUID; the
//! packager writes one .fmu per entry. Adding a model is one line here.

use crate::fmi2::erased::ModelEntry;
use crate::model::Model;

/// A model as the library and the packager see it.
pub struct Registered {
    /// What fmi2Instantiate needs.
    pub fmi: ModelEntry,
    /// modelDescription.xml of the model.
    pub model_description: fn() -> String,
    /// modelDescription.xml with every Enumeration as an Integer (`--enumerations-as-integers`).
    pub model_description_integer_switches: fn() -> String,
    /// documentation/index.html of the model.
    pub documentation: fn() -> String,
    /// The variable table as Markdown (docs/variables/<modelIdentifier>.md).
    pub variables_markdown: fn() -> String,
    /// One-line description.
    pub description: &'static str,
}

impl Registered {
    pub const fn of<M: Model>() -> Registered {
        Registered {
            fmi: ModelEntry::of::<M>(),
            model_description: crate::fmu::xml::model_description::<M>,
            model_description_integer_switches: crate::fmu::xml::model_description_integer_switches::<M>,
            documentation: crate::fmu::docs::documentation::<M>,
            variables_markdown: crate::fmu::docs::variables_markdown::<M>,
            description: M::DESCRIPTION,
        }
    }
}

/// Every model exported by the library (immutable; no global mutable state).
pub static MODELS: &[Registered] = &[
    Registered::of::<crate::vehicle::tatra815::Tatra815>(),
    Registered::of::<crate::vehicle::mis2::Mis2>(),
    Registered::of::<crate::vehicle::oscillator::OscillatorPosition>(),
    Registered::of::<crate::vehicle::oscillator::OscillatorVelocity>(),
    Registered::of::<crate::vehicle::tyre_fmu::TyreFmu>(),
    Registered::of::<crate::vehicle::car::Car>(),
    Registered::of::<crate::powertrain::engine::Engine>(),
    Registered::of::<crate::powertrain::driver::Driver>(),
    Registered::of::<crate::powertrain::road_fmu::RoadFmu>(),
    Registered::of::<crate::vehicle::track_driver_fmu::TrackDriverFmu>(),
];

/// The registered model with this identifier.
pub fn by_identifier(id: &str) -> Option<&'static Registered> {
    MODELS.iter().find(|r| r.fmi.identifier == id)
}

/// The identifiers of all models, for messages.
pub fn identifiers() -> Vec<&'static str> {
    MODELS.iter().map(|r| r.fmi.identifier).collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_registered_model_describes_itself() {
        for r in super::MODELS {
            assert!((r.model_description)().contains("fmiModelDescription"), "{}", r.description);
        }
    }
}
