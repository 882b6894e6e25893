//! The MPC controllers of the study (CO-MPC1, EO-MPC1/2/3) built on the `ocp` solver and a `uuv` model.
