//! Parameter sweeps (docs/sweep.md): a SPEC (JSON) names an FMU or one of
//! the studies, the parameter sets (products of lists, explicit cases, a
//! range of seeds), the outputs and the statistics kept per run; the runs go
//! on all cores and give one table row each.
//!
//! - [`spec`]: the SPEC, its checks (errors name the JSON path) and the cases;
//! - [`stats`]: the per-run statistics (min, max, mean, RMS, σ, DLC, final,
//!   percentiles);
//! - [`run`]: the runs on a rayon pool, the table and its CSV;
//! - [`figure`]: a statistic over a parameter, as lines for `wheelroad sweep --plot`;
//! - [`journal`]: every finished run appended as it finishes, for `wheelroad sweep --resume`.

pub mod figure;
pub mod journal;
pub mod run;
pub mod spec;
pub mod stats;

pub use run::{run, Row, Table};
pub use spec::{Case, Param, Spec, Study, Target};
pub use stats::Statistic;
