//! Packaging: modelDescription.xml from the variable table, the
//! documentation page, and the .fmu archive.

pub mod docs;
pub mod package;
pub mod ssp;
pub mod xml;
