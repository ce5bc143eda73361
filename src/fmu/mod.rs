//! Packaging: modelDescription.xml, documentation page, .fmu archive.
