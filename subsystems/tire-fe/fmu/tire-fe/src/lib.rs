//! The `tire-fe` unit as an FMI 2.0 Co-Simulation shared library (work in progress).
