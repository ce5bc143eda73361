//! The tyre layer: between road and vehicle. It turns what the road offers
//! (its grip, through a friction law over the vehicle speed) and what the
//! wheel does (load, slip, camber) into the forces and moments at the
//! contact patch. It knows no vehicle and no FFI: the vehicle models call
//! it, the FMUs expose it.
//!
//! - [`friction`]: the grip coefficient μ(V) of the road over the vehicle
//!   speed (Lamm–Herring, Stribeck, simplified Stribeck, the texture form,
//!   the inverted Stribeck fit) and how it sets the Magic Formula's peak,
//!   λ_μ = μ_s · μ_law(V) / μ_file (see `docs/friction.md`).

pub mod friction;
