//! FE tooth and mesh stiffness across mesh positions (eqs 23–28).

pub mod config;
pub mod crack;
pub mod crack_stress;
pub mod cracked;
pub mod helical3d;
pub mod mesh_cycle;
pub mod mesh_tooth;
pub mod stage;
pub mod tooth;
