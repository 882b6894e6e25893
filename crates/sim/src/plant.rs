//! The plant: the high-fidelity vehicle simulator (SPEC §3).
