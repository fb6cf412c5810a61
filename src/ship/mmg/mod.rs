//! The MMG standard model of Yasukawa & Yoshimura (2015), "Introduction of MMG standard method
//! for ship maneuvering predictions", J Mar Sci Technol 20:37-52: hull, propeller and rudder as
//! separate modules, each in its own file here. Prime system L d (as the thesis's L T); forces at
//! midship; v is the sway velocity at midship (v_m in the paper).
//!
//! Equations of motion (their eq 4), as [`crate::ship::Ship`] assembles them:
//!   (m + mx) du/dt - (m + my) v r - xG m r^2     = X_H + X_R + X_P
//!   (m + my) dv/dt + xG m dr/dt + (m + mx) u r   = Y_H + Y_R
//!   (IzG + xG^2 m + Jz) dr/dt + xG m (dv/dt + u r) = N_H + N_R
//! Bundled ship: `kvlcc2`, coefficients of README "Models and their sources".

pub mod crossflow;
pub mod hull;
pub mod motion;
pub mod propeller;
pub mod rudder;
