//! Shallow-water corrections of a hull model: the Kijima factors on the sway and yaw
//! derivatives, and the surge-resistance factor. Both are evaluated once per step (not once per
//! RK4 stage) from the vessel's effective draught and the local depth.

pub mod kijima;
pub mod surge;
