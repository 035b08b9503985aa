//! # vehicles: the hardware of rvd
//!
//! Vehicle definitions (`vehicles/*.toml`) and the models that turn commands into forces,
//! torques and propellant flow: mass properties and tanks, OMPS engines with gimbal
//! actuators, ACPS jets, docking interfaces, a target's own attitude control
//! ([`attitude_control`]: CMGs on the true state), and the sensors ([`sensors`]) that turn truth
//! into the flight computer's sensor frames (`gnc::io`).
//!
//! Reading a vehicle file: [`load::load_vehicle`] parses it ([`file`](mod@file)), converts
//! units ([`units`]) and checks it ([`check`]), giving a [`model::VehicleModel`] or a
//! [`error::VehicleError`] located to file, line, column and key ([`diag`]).

pub mod attitude_control;
pub mod check;
pub mod diag;
pub mod docking;
pub mod dynamics;
pub mod error;
pub mod file;
pub mod load;
pub mod located;
pub mod model;
pub mod propulsion;
pub mod sensors;
pub mod units;
