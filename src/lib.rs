//! odelab: a symbolic + numeric teaching engine for differential equations
//! in mechanical vibrations.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod syntax;
