//! The road-surface options `wheelroad track` and `wheelroad braking` share: the stochastic-uneven
//! road's `--unevenness` and `--path-const` (docs/roads.md, "Stochastic-uneven surface") and the
//! ISO 8608 `--class`, declared once (flattened into both commands' arguments) and checked once,
//! with the same messages.

use anyhow::{bail, Result};
use clap::Args;
use wheelroad::road::iso8608::RoadClass;

/// `--unevenness`, `--path-const` and `--class` of `--surface uneven` and `--surface iso`.
#[derive(Args)]
pub struct SurfaceArgs {
    /// Unevenness i of --surface uneven: share of the road covered by defects (0–1)
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub unevenness: f64,
    /// path_const of --surface uneven: the largest defect depth/height [m]
    #[arg(long, default_value_t = 0.03, allow_negative_numbers = true)]
    pub path_const: f64,
    /// ISO 8608 class A–H of --surface iso
    #[arg(long, default_value = "C")]
    pub class: String,
}

impl SurfaceArgs {
    /// `--class`: one letter A … H (either case, blanks around it ignored). It is checked whatever
    /// `--surface` says, so that a bad letter is never silently passed over.
    pub fn road_class(&self) -> Result<RoadClass> {
        let mut ch = self.class.trim().chars();
        match (ch.next(), ch.next()) {
            (Some(c), None) => RoadClass::from_letter(c),
            _ => None,
        }
        .ok_or_else(|| anyhow::anyhow!("--class '{}' is not an ISO 8608 road class: give one of A … H", self.class))
    }

    /// `--unevenness` a share i ∈ [0, 1] and `--path-const` a depth in [0, 0.2] m (checked whatever
    /// `--surface` says).
    pub fn check_uneven(&self) -> Result<()> {
        if !(0.0..=1.0).contains(&self.unevenness) {
            bail!("--unevenness {} must be a share in [0, 1]", self.unevenness);
        }
        if !(self.path_const.is_finite() && (0.0..=0.2).contains(&self.path_const)) {
            bail!("--path-const {} m must be in [0, 0.2] m", self.path_const);
        }
        Ok(())
    }
}
