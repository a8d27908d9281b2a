//! Finite-element tire: Mooney-Rivlin hexahedral tread and sidewalls, carcass, gas cavity (work in progress).
