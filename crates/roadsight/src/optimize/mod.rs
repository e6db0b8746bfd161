//! Optimizers that place sensors.
//!
//! - [`search`]: the search space of one added sensor (bounds, bits, mount areas).
//! - [`ga`]: the genetic algorithm of Kim et al. 2023.
//! - [`cmaes`]: CMA-ES with IPOP and BIPOP restarts; [`pose_cmaes`] places lidars with it, one
//!   after another as the GA does, then all together (joint placement).
//! - [`random`]: uniform random search, the floor.
//! - [`solver`]: the [`solver::PoseSolver`] trait the GA, CMA-ES and random search implement;
//!   [`registry`]: them by name.
//! - [`sequential`]: the paper's sequential placement: the fixed sensors stay, each searched
//!   sensor is added in turn by any solver, maximising the LO of all together.

pub mod cmaes;
pub mod es;
pub mod ga;
pub mod pose_cmaes;
pub mod random;
pub mod registry;
pub mod search;
pub mod sequential;
pub mod solver;
