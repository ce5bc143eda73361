//! The import side: loads and runs any FMI 2.0 Co-Simulation FMU.
