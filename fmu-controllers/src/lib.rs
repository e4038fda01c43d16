//! Trajectories and controllers (SPEC §6, §7). Filled by the controller issues.
